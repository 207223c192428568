// The nominal door model against hand-computed gravity (Eq. (4.5)) and the simulator's
// independent DoorGravity on the same door data.
#include "activedoor/door_model/swing_door_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activedoor/sim/door_gravity.h"

namespace activedoor::door_model {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SwingDoorModel, LevelCarWithVerticalHingeHasNoGravityTorque) {
  SwingDoorModelParams p;
  p.hinge_lower = {0, 0, 0};
  p.hinge_upper = {0, 0, 1};
  p.cog = {0.65, 0, 0.3};
  const SwingDoorModel model(p);
  EXPECT_NEAR(model.cog_lever(), 0.65, 1e-12);
  for (double phi : {0.0, 0.5, 1.2}) EXPECT_NEAR(model.GravityTorque(phi, {}), 0.0, 1e-12);
}

TEST(SwingDoorModel, PitchedCarGivesMgLSinThetaAtTheDirectionOfTilt) {
  // Vertical hinge, door along +x when closed, car pitched nose down by 5 deg: gravity has a
  // component -g sin(5 deg) along x (rearward axis), i.e. along -e1. The torque is
  // m l g.e2 cos - m l g.e1 sin = m l g sin(5 deg) sin(phi).
  SwingDoorModelParams p;
  p.hinge_lower = {0, 0, 0};
  p.hinge_upper = {0, 0, 1};
  p.cog = {0.65, 0, 0.3};
  const SwingDoorModel model(p);
  const Inclination pitched{.pitch = 5 * kDeg};
  for (double phi : {0.0, 0.3, 1.0}) {
    EXPECT_NEAR(model.GravityTorque(phi, pitched),
                26.0 * 0.65 * kGravity * std::sin(5 * kDeg) * std::sin(phi), 1e-9);
  }
}

TEST(SwingDoorModel, MatchesTheSimulatorGravityOnTheShippedDoor) {
  const SwingDoorModel model;
  const SwingDoorModelParams& p = model.params();
  sim::DoorGravity gravity(p.mass, p.hinge_lower, p.hinge_upper, p.cog);
  for (const Inclination v : {Inclination{}, Inclination{5 * kDeg, 0}, Inclination{0, 5 * kDeg},
                              Inclination{-3 * kDeg, 4 * kDeg}}) {
    gravity.SetVehicleInclination({v.pitch, v.roll});
    for (double phi = 0.0; phi < 1.3; phi += 0.1) {
      EXPECT_NEAR(model.GravityTorque(phi, v), gravity.Torque(phi), 1e-9);
      EXPECT_NEAR(model.TangentialGravity(phi, v), gravity.TangentialGravity(phi), 1e-12);
    }
  }
}

TEST(SwingDoorModel, SlopesAreTheDerivatives) {
  const SwingDoorModel model;
  const Inclination v{4 * kDeg, -2 * kDeg};
  const double h = 1e-6;
  for (double phi = 0.0; phi < 1.3; phi += 0.2) {
    const double numeric = (model.GravityTorque(phi + h, v) - model.GravityTorque(phi - h, v)) / (2 * h);
    EXPECT_NEAR(model.GravityTorqueSlope(phi, v), numeric, 1e-6);
    const double numeric_t =
        (model.TangentialGravity(phi + h, v) - model.TangentialGravity(phi - h, v)) / (2 * h);
    EXPECT_NEAR(model.TangentialGravitySlope(phi, v), numeric_t, 1e-7);
  }
}

TEST(SwingDoorModel, AccelerometerSeesLeverTimesAccelerationMinusGravity) {
  const SwingDoorModel model;
  const Inclination v{0, 5 * kDeg};
  EXPECT_NEAR(model.AccelerometerReading(0.4, 2.0, v), 1.0 * 2.0 - model.TangentialGravity(0.4, v),
              1e-12);
}

}  // namespace
}  // namespace activedoor::door_model
