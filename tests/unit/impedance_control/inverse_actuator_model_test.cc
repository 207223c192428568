// The inverse actuator model (5.10) against the simulator's spindle drive and kinematics
// (sim/params/spindle_actuator.yaml): the current it predicts is the current the simulated
// drive needs for that force.
#include "activedoor/impedance_control/inverse_actuator_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
        // Within the finite-slope band the model is continuous where the drive's sign() jumps.
        if (std::abs(rate * speed) >= s.efficiency_blend_speed || speed == 0.0) {
          EXPECT_NEAR(model.Current(torque, phi, speed), expected, 1e-9)
              << phi << " " << torque << " " << speed;
        }
        // And the drive, given that current, produces the torque (5.10 read forwards).
        if (std::abs(rate * speed) > s.efficiency_blend_speed) {
          EXPECT_NEAR(drive.RodForce(expected, rate * speed) * rate, torque, 1e-6);
        }
      }
    }
  }
}

TEST(InverseActuatorModel, CurrentIsContinuousThroughZeroMotorSpeed) {
  const InverseActuatorModel model({});
  const InverseActuatorModelParams& p = model.params();
  // Steepest slope in the rod speed x_dot: the Coulomb ramp F_c / v_b and b through
  // 1 / (c_m eta_mot r), plus the efficiency blend: d(1/eta)/dx_dot is at most
  // (1/eta_gen - eta_mot) / (eta_mot^2 v_b), times F / (c_m r). Sampled on a fine grid.
  const double rate = model.StrokeRate(0.5);
  const double h = 1e-6;  // [rad/s] door speed step
  double worst = 0.0;
  for (double v = -0.1; v < 0.1; v += h) {
    worst =
        std::max(worst, std::abs(model.Current(10.0, 0.5, v + h) - model.Current(10.0, 0.5, v)));
  }
  const double f = 10.0 / rate;
  const double em = p.efficiency_motoring;
  const double slope =
      ((p.coulomb_friction / p.efficiency_blend_speed + p.viscous_friction) / em +
       f * (1.0 / p.efficiency_generating - em) / (em * em * p.efficiency_blend_speed)) /
      (p.torque_constant * p.ratio);
  EXPECT_LE(worst, slope * rate * h * 1.01) << "no jump";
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
