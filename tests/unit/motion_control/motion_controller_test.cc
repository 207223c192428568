// The feedback-linearising PD law (5.11, 5.12) term by term against the nominal door model.
#include "activedoor/motion_control/motion_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace activedoor::motion_control {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(MotionController, DampingIsCriticalKdEqualsTwoSqrtKp) {
  for (const double kp : {1.0, 100.0, 225.0, 900.0}) {
    const MotionController c(door_model::SwingDoorModel(), {.kp = kp});
    EXPECT_DOUBLE_EQ(c.kd(), 2.0 * std::sqrt(kp));
  }
}

TEST(MotionController, DoorHeldOnItsReferenceGetsExactlyTheGravityCompensation) {
  const door_model::SwingDoorModel model;
  const MotionController c(model);
  const door_model::Inclination inclined{.pitch = 5 * kDeg, .roll = -3 * kDeg};
  for (const double phi : {0.1, 0.6, 1.1}) {
    const ControlTorque out =
        c.Compute({.position = phi}, {.position = phi, .inclination = inclined});
    EXPECT_NEAR(out.torque, -model.GravityTorque(phi, inclined), 1e-12) << phi;
    EXPECT_NE(out.torque, 0.0) << "the inclined car pulls the door";
  }
}

TEST(MotionController, OnTrackItFeedsForwardInertiaAndFrictionAlongTheReference) {
  const door_model::SwingDoorModel model;
  const MotionController c(model, {.friction_speed_band = 0.02});
  const ControlTorque opening = c.Compute({.position = 0.5, .velocity = 0.4, .acceleration = 0.8},
                                          {.position = 0.5, .velocity = 0.4});
  EXPECT_NEAR(opening.torque,
              14.38 * 0.8 - model.GravityTorque(0.5, {}) + model.params().hinge_friction, 1e-9);
  const ControlTorque slow_closing =
      c.Compute({.position = 0.5, .velocity = -0.01}, {.position = 0.5, .velocity = -0.01});
  EXPECT_NEAR(slow_closing.torque,
              -model.GravityTorque(0.5, {}) - 0.5 * model.params().hinge_friction, 1e-9)
      << "half the friction at half the band";
}

TEST(MotionController, ErrorsActThroughKpAndKdScaledByTheInertia) {
  const door_model::SwingDoorModel model;
  const MotionController c(model, {.kp = 100.0, .torque_limit = 1e3});
  const ControlTorque out = c.Compute({.position = 0.51}, {.position = 0.5, .velocity = 0.02});
  EXPECT_NEAR(out.position_error, 0.01, 1e-12);
  EXPECT_NEAR(out.commanded_acceleration, 100.0 * 0.01 - 20.0 * 0.02, 1e-12);
  EXPECT_NEAR(out.torque, 14.38 * 0.6 - model.GravityTorque(0.5, {}), 1e-9);
}

TEST(MotionController, TorqueIsSaturatedAtTheLimit) {
  const MotionController c(door_model::SwingDoorModel(), {.torque_limit = 50.0});
  const ControlTorque out = c.Compute({.position = 1.0}, {.position = 0.5});
  EXPECT_TRUE(out.saturated);
  EXPECT_DOUBLE_EQ(out.torque, 50.0);
  EXPECT_GT(out.unsaturated, 50.0);
  EXPECT_DOUBLE_EQ(c.Compute({.position = 0.0}, {.position = 0.5}).torque, -50.0);
}

TEST(MotionController, ErrorDecaysCriticallyDampedOnTheNominalDoor) {
  // Nominal door J phiddot = tau_G + tau - tau_F sign(phidot), level car. With the law the
  // error obeys e'' + 2 w e' + w^2 e = 0: from e0 at rest it decays as e0 (1 + w t) e^{-w t}
  // and never changes sign.
  const door_model::SwingDoorModel model;
  const MotionController c(model, {.kp = 225.0, .torque_limit = 1e3, .friction_compensation = 0.0});
  double phi = 0.49;
  double v = 0.0;
  const double dt = 1e-4;
  const double w = 15.0;
  double t = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double tau = c.Compute({.position = 0.5}, {.position = phi, .velocity = v}).torque;
    const double acc = (model.GravityTorque(phi, {}) + tau) / model.inertia();
    v += acc * dt;
    phi += v * dt;
    t += dt;
    const double expected = 0.01 * (1.0 + w * t) * std::exp(-w * t);
    ASSERT_NEAR(0.5 - phi, expected, 2e-4) << "t " << t;
    ASSERT_GE(0.5 - phi, -1e-6) << "no overshoot, t " << t;
  }
}

TEST(MotionController, BadParametersAreNamed) {
  EXPECT_EQ(ValidateParams(MotionControllerParams{}), "");
  EXPECT_NE(ValidateParams(MotionControllerParams{.kp = 0.0}).find("kp"), std::string::npos);
  EXPECT_NE(ValidateParams(MotionControllerParams{.torque_limit = -1.0}).find("torque_limit"),
            std::string::npos);
  EXPECT_NE(ValidateParams(MotionControllerParams{.friction_compensation = 3.0})
                .find("friction_compensation"),
            std::string::npos);
}

}  // namespace
}  // namespace activedoor::motion_control
