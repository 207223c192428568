// DoorEkf on recorded swings of the simulator's plant with its sensors: accuracy against
// ground truth, inclination, covariance, life cycle and bad input.
#include "activedoor/state_estimation/door_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>

#include "simulated_swing.h"

namespace activedoor::state_estimation {
namespace {

using test_support::MatchingEkfParams;
using test_support::SimulateSwing;
using test_support::SwingSample;
using test_support::SwingSpec;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Errors {
  double velocity_rms = 0.0;        // [rad/s]
  double angle_rms = 0.0;           // [rad]
  double acceleration_mean = 0.0;   // [rad/s^2] bias
  double predicted_velocity_stddev = 0.0;  // [rad/s] mean sqrt(P11) over the same samples
  double peak_speed = 0.0;          // [rad/s] of the truth
};

// Runs the filter over the record; errors from 0.5 s on (after initial convergence).
Errors RunFilter(const std::vector<SwingSample>& record, const DoorEkfParams& params,
           bool use_inclination = true) {
  DoorEkf ekf(params, door_model::SwingDoorModel{});
  Errors e;
  double sv = 0.0, sa = 0.0, sb = 0.0, sp = 0.0;
  int n = 0;
  for (const SwingSample& s : record) {
    DoorMeasurement z = s.measurement;
    if (!use_inclination) z.inclination = {};
    ekf.Step(s.stamp_ns, z);
    if (s.stamp_ns < 500'000'000) continue;
    sv += std::pow(ekf.velocity() - s.velocity, 2);
    sa += std::pow(ekf.angle() - s.angle, 2);
    sb += ekf.acceleration() - s.acceleration;
    sp += std::sqrt(ekf.covariance()(1, 1));
    e.peak_speed = std::max(e.peak_speed, std::abs(s.velocity));
    ++n;
  }
  e.velocity_rms = std::sqrt(sv / n);
  e.angle_rms = std::sqrt(sa / n);
  e.acceleration_mean = sb / n;
  e.predicted_velocity_stddev = sp / n;
  return e;
}

TEST(DoorEkf, VelocityOfASimulatedUserSwingIsWithinTheNoiseBound) {
  const auto record = SimulateSwing({});
  const Errors e = RunFilter(record, MatchingEkfParams());
  std::printf("velocity rms %.5f rad/s (filter's own stddev %.5f), angle rms %.2e rad, "
              "peak speed %.2f rad/s\n",
              e.velocity_rms, e.predicted_velocity_stddev, e.angle_rms, e.peak_speed);
  ASSERT_GT(e.peak_speed, 1.0) << "the swing must be a real one";
  // Bound from the noise: differencing the encoder alone over 10 ms (two quantisation errors
  // of step/sqrt(12)) gives step/sqrt(6)/0.01 s = 5.3e-3 rad/s; fusing the accelerometer must
  // do better than that.
  const double encoder_difference = test_support::EncoderStep() / std::sqrt(6.0) / 0.01;
  EXPECT_LT(e.velocity_rms, encoder_difference);
  // The filter's covariance must be honest about its error (within a factor 2).
  EXPECT_LT(e.velocity_rms, 2.0 * e.predicted_velocity_stddev);
  EXPECT_LT(e.angle_rms, 2.0 * test_support::EncoderStep());
}

}  // namespace
}  // namespace activedoor::state_estimation
