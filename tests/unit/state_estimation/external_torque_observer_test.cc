// ExternalTorqueObserver: the inverse door model on exact states, and together with the EKF on
// the simulator's plant pushed by a known constant user torque.
#include "activedoor/state_estimation/external_torque_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activedoor/state_estimation/door_ekf.h"
#include "simulated_swing.h"

namespace activedoor::state_estimation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const door_model::SwingDoorModel model;

// The door state the nominal model gives for the torques named.
Eigen::Vector3d StateFor(double phi, double velocity, double tau_ext, double tau_a,
                         const door_model::Inclination& incl) {
  const double friction = velocity > 0 ? 4.0 : (velocity < 0 ? -4.0 : 0.0);
  const double a = (model.GravityTorque(phi, incl) + tau_a + tau_ext - friction) / model.inertia();
  return {phi, velocity, a};
}

TEST(ExternalTorqueObserver, InvertsTheDoorModelAndLeavesTheActuatorTorqueOut) {
  ExternalTorqueObserver observer({}, model);
  const door_model::Inclination incl{.pitch = 2.0 * kDeg, .roll = 5.0 * kDeg};
  for (double v : {-0.8, 0.5}) {
    const Eigen::Vector3d x = StateFor(0.6, v, 7.0, 30.0, incl);
    const ExternalTorqueEstimate e = observer.Raw(x, Eigen::Matrix3d::Zero(), incl, 30.0);
    EXPECT_NEAR(e.torque, 7.0, 1e-9) << "velocity " << v;
    EXPECT_NEAR(e.variance, 0.0, 1e-12) << "moving: friction direction known, exact state";
  }
}

TEST(ExternalTorqueObserver, VarianceComesFromTheCovarianceAndTheUnknownStaticFriction) {
  ExternalTorqueObserver observer({}, model);
  const door_model::Inclination incl{};
  Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
  p(2, 2) = 0.01;  // (0.1 rad/s^2)^2
  const Eigen::Vector3d moving(0.6, 0.5, 0.0);
  EXPECT_NEAR(observer.Raw(moving, p, incl, 0.0).variance, model.inertia() * model.inertia() * 0.01,
              1e-9);
  // At rest the friction may hold anything within +-tau_F: uniform, variance tau_F^2/3, and
  // its term is left out of the estimate.
  const Eigen::Vector3d resting(0.6, 0.0, 0.0);
  const ExternalTorqueEstimate rest = observer.Raw(resting, p, incl, 0.0);
  EXPECT_NEAR(rest.variance, model.inertia() * model.inertia() * 0.01 + 16.0 / 3.0, 1e-9);
  EXPECT_NEAR(rest.torque, -model.GravityTorque(0.6, incl), 1e-9);
}

TEST(ExternalTorqueObserver, SmoothingFollowsAStepWithItsTimeConstant) {
  ExternalTorqueObserver observer({.time_constant = 0.01}, model);
  const door_model::Inclination incl{};
  const Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
  observer.Update(0, StateFor(0.6, 0.5, 0.0, 0.0, incl), p, incl, 0.0);
  EXPECT_NEAR(observer.estimate().torque, 0.0, 1e-9);
  for (int ms = 1; ms <= 10; ++ms) {
    observer.Update(ms * 1'000'000LL, StateFor(0.6, 0.5, 10.0, 0.0, incl), p, incl, 0.0);
  }
  EXPECT_NEAR(observer.estimate().torque, 10.0 * (1.0 - std::exp(-1.0)), 1e-6);
}

// The simulator's door without its detent (the part of the plant the nominal model leaves
// out on purpose) pushed by a constant 20 N m from 0.3 rad: the observer must see those 20 N m.
void ExpectRecoversConstantUserTorque(double roll) {
  test_support::SwingSpec spec;
  spec.detent = false;
  spec.constant_user_torque = 20.0;
  spec.initial_angle = 0.3;
  spec.roll = roll;
  spec.duration = 0.9;
  const auto record = test_support::SimulateSwing(spec);
  DoorEkf ekf(test_support::MatchingEkfParams(), model);
  ExternalTorqueObserver observer({}, model);
  double sum = 0.0, sum_sq = 0.0, stddev = 0.0;
  int n = 0;
  for (const auto& s : record) {
    ekf.Step(s.stamp_ns, s.measurement);
    observer.Update(s.stamp_ns, ekf.state(), ekf.covariance(), s.measurement.inclination, 0.0);
    if (s.stamp_ns < 200'000'000) continue;  // filter settled, door clearly moving
    ASSERT_GT(s.velocity, 0.05);
    ASSERT_LT(s.angle, 1.15) << "must not reach the end stop (1.2 rad) within the window";
    const double error = observer.estimate().torque - 20.0;
    sum += error;
    sum_sq += error * error;
    stddev += std::sqrt(observer.estimate().variance);
    ++n;
  }
  const double bias = sum / n;
  const double rms = std::sqrt(sum_sq / n);
  std::printf("roll %.0f deg: bias %.3f N m, rms %.3f N m, reported stddev %.3f N m\n", roll / kDeg,
              bias, rms, stddev / n);
  // Plant and nominal model share inertia, gravity and the 4 N m friction; what remains is
  // the ventilation (zero beyond 0.1 rad) and the estimate's noise: J * 0.02 rad/s^2 = 0.3 N m.
  EXPECT_LT(std::abs(bias), 0.3);
  EXPECT_LT(rms, 0.5);
  EXPECT_LT(rms, 3.0 * stddev / n) << "reported variance must cover the error";
}

TEST(ExternalTorqueObserver, RecoversAConstantUserTorqueOnALevelCar) {
  ExpectRecoversConstantUserTorque(0.0);
}

TEST(ExternalTorqueObserver, RecoversAConstantUserTorqueOnACarRolledFiveDegrees) {
  ExpectRecoversConstantUserTorque(5.0 * kDeg);
}

TEST(ExternalTorqueObserver, CheckParamsNamesTheBadParameter) {
  EXPECT_EQ(CheckParams(ExternalTorqueObserverParams{}), "");
  EXPECT_NE(CheckParams({.time_constant = -1.0}).find("time_constant"), std::string::npos);
  EXPECT_NE(CheckParams({.moving_speed = 0.0}).find("moving_speed"), std::string::npos);
}

}  // namespace
}  // namespace activedoor::state_estimation
