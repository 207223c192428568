// DoorEkf on recorded swings of the simulator's plant with its sensors: accuracy against
// ground truth, inclination, covariance, life cycle and bad input.
#include "activedoor/state_estimation/door_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>

#include "activedoor/sim/sensors/door_accelerometer.h"
#include "simulated_swing.h"

namespace activedoor::state_estimation {
namespace {

using test_support::MatchingEkfParams;
using test_support::SimulateSwing;
using test_support::SwingSample;
using test_support::SwingSpec;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Errors {
  double velocity_rms = 0.0;               // [rad/s]
  double angle_rms = 0.0;                  // [rad]
  double acceleration_mean = 0.0;          // [rad/s^2] bias
  double predicted_velocity_stddev = 0.0;  // [rad/s] mean sqrt(P11) over the same samples
  double peak_speed = 0.0;                 // [rad/s] of the truth
  double largest_offset = 0.0;             // [m/s^2] largest |accelerometer offset| estimated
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
    e.largest_offset = std::max(e.largest_offset, std::abs(ekf.accelerometer_bias()));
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
  std::printf(
      "velocity rms %.5f rad/s (filter's own stddev %.5f), angle rms %.2e rad, "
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

TEST(DoorEkf, InclinationOfFiveDegreesDoesNotBiasTheEstimate) {
  SwingSpec spec;
  spec.roll = 5.0 * kDeg;
  const auto record = SimulateSwing(spec);
  const Errors flat = RunFilter(SimulateSwing({}), MatchingEkfParams());
  const Errors inclined = RunFilter(record, MatchingEkfParams());
  const Errors ignored = RunFilter(record, MatchingEkfParams(), /*use_inclination=*/false);
  std::printf(
      "acceleration bias: inclined %.4f, inclination ignored %.4f rad/s^2; velocity rms "
      "flat %.5f, inclined %.5f, ignored %.5f rad/s; largest offset estimate inclined "
      "%.4f, ignored %.4f m/s^2\n",
      inclined.acceleration_mean, ignored.acceleration_mean, flat.velocity_rms,
      inclined.velocity_rms, ignored.velocity_rms, inclined.largest_offset, ignored.largest_offset);
  // With the inclination the mean acceleration error stays below the accelerometer's
  // resolution over r (0.01 rad/s^2), the velocity is as good as on a level car, and the
  // accelerometer-offset state has little to take up (within two converter steps).
  EXPECT_LT(std::abs(inclined.acceleration_mean), 0.01);
  EXPECT_LT(inclined.velocity_rms, 1.5 * flat.velocity_rms);
  EXPECT_LT(inclined.largest_offset, 2.0 * MatchingEkfParams().accelerometer_resolution);
  // Ignoring 5 deg misreads g.t(phi) by up to g sin(5 deg) = 0.86 m/s^2, varying with phi over
  // the swing: the offset state has to chase it and the acceleration goes biased.
  EXPECT_GT(ignored.largest_offset, 0.3);
  EXPECT_GT(std::abs(ignored.acceleration_mean), 5.0 * std::abs(inclined.acceleration_mean));
  EXPECT_GT(ignored.velocity_rms, inclined.velocity_rms);
}

// What the accelerometer reads beside the model: a mounting error of the inclination sensor
// of 1 deg (g.t(phi) off by up to 0.17 m/s^2) or a zero-g offset of 0.1 m/s^2 (10 mg) of the
// accelerometer. The offset state learns either from the encoder; without it the velocity
// error grows with the offset.
TEST(DoorEkf, AccelerometerOffsetStateTakesUpInclinationAndZeroGErrors) {
  SwingSpec spec;
  spec.roll = 5.0 * kDeg;
  const auto clean = SimulateSwing(spec);
  const Errors reference = RunFilter(clean, MatchingEkfParams());
  DoorEkfParams without_offset = MatchingEkfParams();
  without_offset.accelerometer_bias_drift = 0.0;
  without_offset.initial_accelerometer_bias_stddev = 0.0;
  for (const auto& [inclination_error, zero_g_offset] :
       {std::pair{1.0 * kDeg, 0.0}, std::pair{0.0, 0.1}}) {
    auto record = clean;
    for (auto& s : record) {
      s.measurement.inclination.roll -= inclination_error;
      *s.measurement.accelerometer += zero_g_offset;
    }
    const Errors with = RunFilter(record, MatchingEkfParams());
    const Errors without = RunFilter(record, without_offset);
    std::printf(
        "inclination error %.1f deg, zero-g offset %.2f m/s^2: velocity rms %.5f rad/s "
        "with the offset state, %.5f without (%.5f without either error)\n",
        inclination_error / kDeg, zero_g_offset, with.velocity_rms, without.velocity_rms,
        reference.velocity_rms);
    EXPECT_LT(with.velocity_rms, 1.2 * reference.velocity_rms);
    EXPECT_GT(without.velocity_rms, 2.5 * with.velocity_rms);
  }
}

TEST(DoorEkf, CovarianceShrinksFromInitialisationAndStaysPositiveDefinite) {
  const auto record = SimulateSwing({});
  DoorEkf ekf(MatchingEkfParams(), door_model::SwingDoorModel{});
  ASSERT_EQ(ekf.Step(record[0].stamp_ns, record[0].measurement), StepOutcome::kInitialised);
  const Eigen::Matrix3d initial = ekf.covariance();
  double smallest_eigenvalue = std::numeric_limits<double>::infinity();
  double largest_asymmetry = 0.0;
  for (std::size_t i = 1; i < record.size(); ++i) {
    ASSERT_EQ(ekf.Step(record[i].stamp_ns, record[i].measurement), StepOutcome::kUpdated);
    const Eigen::Matrix3d p = ekf.covariance();
    largest_asymmetry = std::max(largest_asymmetry, (p - p.transpose()).cwiseAbs().maxCoeff());
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p).eigenvalues();
    smallest_eigenvalue = std::min(smallest_eigenvalue, eig.minCoeff());
  }
  const Eigen::Matrix3d final_p = ekf.covariance();
  // Each variance ends far below where it started: the angle at the encoder's quantisation
  // (step^2/12), velocity and acceleration by orders of magnitude below the initial guess.
  EXPECT_LT(final_p(0, 0), std::pow(test_support::EncoderStep(), 2) / 12.0);
  EXPECT_LT(final_p(1, 1), 1e-4 * initial(1, 1));
  EXPECT_LT(final_p(2, 2), 1e-3 * initial(2, 2));
  EXPECT_GT(smallest_eigenvalue, 0.0);
  EXPECT_LT(largest_asymmetry, 1e-15);
}

TEST(DoorEkf, InitialisesFromTheFirstPotentiometerReadingOnly) {
  DoorEkf ekf(MatchingEkfParams(), door_model::SwingDoorModel{});
  DoorMeasurement z;
  z.encoder = 0.5;
  z.accelerometer = 0.0;
  EXPECT_EQ(ekf.Step(1'000'000, z), StepOutcome::kWaitingForPotentiometer);
  EXPECT_FALSE(ekf.initialised());
  z.potentiometer = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ekf.Step(2'000'000, z), StepOutcome::kWaitingForPotentiometer);
  EXPECT_EQ(ekf.counters().non_finite, 1u);
  z.potentiometer = 0.501;
  EXPECT_EQ(ekf.Step(3'000'000, z), StepOutcome::kInitialised);
  EXPECT_TRUE(ekf.initialised());
  // The encoder of the same frame refines the potentiometer's angle at once.
  EXPECT_NEAR(ekf.angle(), 0.5, 1e-4);
  EXPECT_EQ(ekf.velocity(), 0.0);
}

// The accelerometer joins late (the inclination became known only then): its sensor state s,
// predicted meanwhile from h with a level car's g . t(phi), is 1.5 m/s^2 off on a car rolled by
// 10 deg. Taken as a measurement of the door's motion, that would be 1.5 rad/s^2 of a door that
// stands. Seeded from the first reading instead, the standing door stays standing: velocity
// within the encoder's noise (its step 1.3e-4 rad over the 10 ms the filter averages, ~0.01
// rad/s) and acceleration well below 0.1 rad/s^2.
TEST(DoorEkf, AccelerometerThatJoinsLateDoesNotMoveAStandingDoor) {
  const door_model::SwingDoorModel model;
  DoorEkf ekf(MatchingEkfParams(), model);
  const door_model::Inclination roll{.pitch = 0.0, .roll = 10.0 * kDeg};
  constexpr double kPhi = 0.5;
  DoorMeasurement z;
  z.potentiometer = kPhi;
  z.encoder = kPhi;
  for (int ms = 1; ms <= 100; ++ms)
    ASSERT_NE(ekf.Step(ms * 1'000'000LL, z), StepOutcome::kRejectedStamp);
  z.accelerometer = model.AccelerometerReading(kPhi, 0.0, roll);
  z.inclination = roll;
  ASSERT_GT(std::abs(*z.accelerometer - model.AccelerometerReading(kPhi, 0.0, {})), 1.0);
  double worst_velocity = 0.0;
  double worst_acceleration = 0.0;
  for (int ms = 101; ms <= 200; ++ms) {
    ekf.Step(ms * 1'000'000LL, z);
    worst_velocity = std::max(worst_velocity, std::abs(ekf.velocity()));
    worst_acceleration = std::max(worst_acceleration, std::abs(ekf.acceleration()));
  }
  EXPECT_LT(worst_velocity, 0.01);
  EXPECT_LT(worst_acceleration, 0.1);
}

TEST(DoorEkf, NonFiniteAndSaturatedReadingsAreSkippedAndCounted) {
  const auto record = SimulateSwing({});
  DoorEkf ekf(MatchingEkfParams(), door_model::SwingDoorModel{});
  std::uint64_t corrupted = 0;
  std::uint64_t clipped = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < 3000; ++i) {
    DoorMeasurement z = record[i].measurement;
    if (i > 0 && i % 10 == 0) {  // every tenth frame one bad reading, rotating over the sensors
      switch ((i / 10) % 4) {
        case 0:
          z.potentiometer = std::numeric_limits<double>::quiet_NaN();
          break;
        case 1:
          z.encoder = std::numeric_limits<double>::infinity();
          break;
        case 2:
          z.accelerometer = -std::numeric_limits<double>::infinity();
          break;
        default:
          z.accelerometer = 16.0;
          ++clipped;
          break;  // the CAN signal's range end
      }
      ++corrupted;
    }
    ekf.Step(record[i].stamp_ns, z);
    if (i >= 500) worst = std::max(worst, std::abs(ekf.velocity() - record[i].velocity));
  }
  EXPECT_EQ(ekf.counters().non_finite + ekf.counters().saturated, corrupted);
  EXPECT_EQ(ekf.counters().saturated, clipped);
  EXPECT_TRUE(std::isfinite(ekf.velocity()));
  EXPECT_LT(worst, 0.01) << "a skipped reading must not disturb the estimate";
}

TEST(DoorEkf, ShortGapIsBridgedLongGapReinitialises) {
  const auto record = SimulateSwing({});
  DoorEkf ekf(MatchingEkfParams(), door_model::SwingDoorModel{});
  for (std::size_t i = 0; i < 1500; ++i) ekf.Step(record[i].stamp_ns, record[i].measurement);
  // 8 frames lost (9 ms between two frames): predicted over, still accurate.
  EXPECT_EQ(ekf.Step(record[1508].stamp_ns, record[1508].measurement), StepOutcome::kUpdated);
  EXPECT_NEAR(ekf.velocity(), record[1508].velocity, 0.01);
  EXPECT_EQ(ekf.counters().gap_resets, 0u);
  // A repeated stamp is ignored.
  EXPECT_EQ(ekf.Step(record[1508].stamp_ns, record[1508].measurement), StepOutcome::kRejectedStamp);
  EXPECT_EQ(ekf.counters().rejected_stamps, 1u);
  // 50 ms lost, longer than max_gap (20 ms): start again from the potentiometer.
  EXPECT_EQ(ekf.Step(record[1558].stamp_ns, record[1558].measurement), StepOutcome::kInitialised);
  EXPECT_EQ(ekf.counters().gap_resets, 1u);
  EXPECT_NEAR(ekf.angle(), record[1558].angle, 1e-3);
  for (std::size_t i = 1559; i < 1700; ++i) ekf.Step(record[i].stamp_ns, record[i].measurement);
  EXPECT_NEAR(ekf.velocity(), record[1699].velocity, 0.01) << "re-converged";
}

TEST(DoorEkf, IncrementalEncoderIsReferencedToThePotentiometer) {
  const auto record = SimulateSwing({});
  std::vector<SwingSample> shifted = record;
  for (auto& s : shifted) *s.measurement.encoder -= 0.3;  // counts from an arbitrary zero
  DoorEkfParams params = MatchingEkfParams();
  params.encoder_referenced_to_potentiometer = true;
  const Errors referenced = RunFilter(shifted, params);
  const Errors absolute = RunFilter(record, MatchingEkfParams());
  std::printf("referenced: angle rms %.2e rad, velocity rms %.5f rad/s; absolute: %.2e, %.5f\n",
              referenced.angle_rms, referenced.velocity_rms, absolute.angle_rms,
              absolute.velocity_rms);
  // The zero comes from one potentiometer reading: off by about its noise and step
  // (sqrt(3.06e-8 + step^2/12) = 3.5e-4 rad) for good, but the velocity is as good as with an
  // absolute encoder.
  const double potentiometer_stddev =
      std::sqrt(params.potentiometer_variance + std::pow(params.potentiometer_resolution, 2) / 12);
  EXPECT_LT(referenced.angle_rms, 3.0 * potentiometer_stddev);
  EXPECT_LT(referenced.velocity_rms, 1.2 * absolute.velocity_rms);
  const Errors unreferenced = RunFilter(shifted, MatchingEkfParams());
  EXPECT_GT(unreferenced.angle_rms, 0.05) << "without referencing the offset shows";
}

TEST(DoorEkf, ModellingTheAccelerometersBandwidthRemovesItsLag) {
  const auto record = SimulateSwing({});
  DoorEkfParams unfiltered = MatchingEkfParams();
  unfiltered.accelerometer_bandwidth = 0.0;  // pretend the 20 Hz sensor were instantaneous
  const Errors matched = RunFilter(record, MatchingEkfParams());
  const Errors mismatched = RunFilter(record, unfiltered);
  std::printf("velocity rms: sensor bandwidth modelled %.5f, ignored %.5f rad/s\n",
              matched.velocity_rms, mismatched.velocity_rms);
  EXPECT_LT(2.0 * matched.velocity_rms, mismatched.velocity_rms);
}

TEST(DoorEkf, DefaultsMatchTheSimulatedSensorsAndTheNominalModel) {
  const DoorEkfParams defaults;
  const DoorEkfParams sim = MatchingEkfParams();
  EXPECT_DOUBLE_EQ(defaults.potentiometer_variance, sim.potentiometer_variance);
  EXPECT_DOUBLE_EQ(defaults.potentiometer_resolution, sim.potentiometer_resolution);
  EXPECT_DOUBLE_EQ(defaults.encoder_resolution, sim.encoder_resolution);
  EXPECT_DOUBLE_EQ(defaults.accelerometer_variance, sim.accelerometer_variance);
  EXPECT_DOUBLE_EQ(defaults.accelerometer_resolution, sim.accelerometer_resolution);
  EXPECT_DOUBLE_EQ(defaults.accelerometer_bandwidth, sim.accelerometer_bandwidth);
  // The lever in the nominal model's y = r phi_ddot - g.t(phi) is the simulated sensor's.
  EXPECT_DOUBLE_EQ(door_model::SwingDoorModelParams{}.accelerometer_lever,
                   sim::DoorAccelerometerParams{}.lever);
}

TEST(DoorEkf, CheckParamsNamesTheBadParameter) {
  EXPECT_EQ(CheckParams(MatchingEkfParams()), "");
  DoorEkfParams p;
  p.jerk_spectral_density = 0.0;
  EXPECT_NE(CheckParams(p).find("jerk_spectral_density"), std::string::npos);
  p = {};
  p.max_gap = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(CheckParams(p).find("max_gap"), std::string::npos);
  p = {};
  p.accelerometer_variance = 0.0;
  p.accelerometer_resolution = 0.0;
  EXPECT_NE(CheckParams(p).find("accelerometer_variance"), std::string::npos);
}

}  // namespace
}  // namespace activedoor::state_estimation
