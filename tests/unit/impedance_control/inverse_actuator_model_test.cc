// The inverse actuator model (5.10) against the simulator's spindle drive and kinematics
// (sim/params/spindle_actuator.yaml): the current it predicts is the current the simulated
// drive needs for that force.
#include "activedoor/impedance_control/inverse_actuator_model.h"

#include <gtest/gtest.h>

#include <string>

#include "activedoor/sim/spindle_drive.h"
#include "activedoor/sim/spindle_kinematics.h"
#include "activedoor/sim/spindle_params.h"

namespace activedoor::impedance_control {
namespace {

sim::SpindleParams Spindle() {
  auto p =
      sim::LoadSpindleParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) + "/spindle_actuator.yaml");
  EXPECT_TRUE(p) << p.message();
  return *p;
}

TEST(InverseActuatorModel, DefaultsAreTheSpindleParameterFile) {
  const sim::SpindleParams s = Spindle();
  const InverseActuatorModelParams p;
  EXPECT_EQ(p.la, s.la);
  EXPECT_EQ(p.lc, s.lc);
  EXPECT_EQ(p.lm, s.lm);
  EXPECT_EQ(p.ratio, s.ratio);
  EXPECT_EQ(p.torque_constant, s.torque_constant);
  EXPECT_EQ(p.efficiency_motoring, s.efficiency_motoring);
  EXPECT_EQ(p.efficiency_generating, s.efficiency_generating);
  EXPECT_EQ(p.efficiency_blend_speed, s.efficiency_blend_speed);
  EXPECT_EQ(p.coulomb_friction, s.coulomb_friction);
  EXPECT_EQ(p.viscous_friction, s.viscous_friction);
}

TEST(InverseActuatorModel, CurrentMatchesTheSimulatedDriveForEveryDirectionOfPowerFlow) {
  const sim::SpindleParams s = Spindle();
  const sim::SpindleDrive drive(s);
  auto kin = sim::SpindleKinematics::Create(s.la, s.lc, s.lm);
  ASSERT_TRUE(kin);
  const InverseActuatorModel model({});
  for (double phi : {0.0, 0.3, 0.7, 1.2}) {
    EXPECT_NEAR(model.StrokeRate(phi), kin->StrokeRate(phi), 1e-12) << phi;
    for (double torque : {-30.0, -5.0, 0.0, 5.0, 30.0}) {
      for (double speed : {-1.0, -0.01, 0.0, 0.01, 1.0}) {
        const double rate = kin->StrokeRate(phi);
        const double expected = drive.Current(torque / rate, rate * speed);
        EXPECT_NEAR(model.Current(torque, phi, speed), expected, 1e-9)
            << phi << " " << torque << " " << speed;
        // And the drive, given that current, produces the torque (5.10 read forwards).
        if (std::abs(rate * speed) > s.efficiency_blend_speed) {
          EXPECT_NEAR(drive.RodForce(expected, rate * speed) * rate, torque, 1e-6);
        }
      }
    }
  }
}

TEST(InverseActuatorModel, BackDrivenMotorNeedsLessCurrentThanMotoring) {
  const InverseActuatorModel model({});
  // Braking an opening door (generating) vs. pushing it open (motoring), same |torque|.
  const double motoring = model.Current(20.0, 0.5, 0.5);
  const double generating = model.Current(-20.0, 0.5, 0.5);
  EXPECT_GT(std::abs(motoring), 0.0);
  EXPECT_LT(std::abs(generating) - model.Current(0.0, 0.5, 0.5),
            std::abs(motoring) - model.Current(0.0, 0.5, 0.5));
}

TEST(InverseActuatorModel, ImpossibleTriangleIsAnErrorNamingTheLengths) {
  InverseActuatorModelParams p;
  p.lm = 1.0;
  EXPECT_NE(CheckInverseActuatorModelParams(p).find("lm = 1"), std::string::npos);
  EXPECT_EQ(CheckInverseActuatorModelParams({}), "");
}

}  // namespace
}  // namespace activedoor::impedance_control
