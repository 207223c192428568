// StartupInclination and FitInclination: the gravity of a standing door from its accelerometer,
// for the moments before the inclination sensor's first reading.
#include "activedoor/state_estimation/startup_inclination.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace activedoor::state_estimation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

door_model::Inclination Roll(double deg) { return {.pitch = 0.0, .roll = deg * kDeg}; }

TEST(FitInclination, ReproducesTheTangentialGravityAtTheAngleWithTheSmallestInclination) {
  const door_model::SwingDoorModel model;
  for (const double phi : {0.0, 0.5, 1.1}) {
    for (const door_model::Inclination truth :
         {Roll(10.0), Roll(-7.0), door_model::Inclination{.pitch = 5 * kDeg, .roll = 3 * kDeg},
          door_model::Inclination{.pitch = -25 * kDeg, .roll = 20 * kDeg}}) {
      const double measured = model.TangentialGravity(phi, truth);
      const door_model::Inclination fit = FitInclination(model, phi, measured);
      // Exact where it was made: the gravity torque that holds the door there is right.
      EXPECT_NEAR(model.GravityTorque(phi, fit), model.GravityTorque(phi, truth), 1e-6)
          << "phi " << phi << " roll " << truth.roll;
      // And no more inclined than the truth: one reading cannot tell pitch from roll, so the
      // fit claims no more than the reading says.
      EXPECT_LE(std::hypot(fit.pitch, fit.roll), std::hypot(truth.pitch, truth.roll) + 1e-9);
    }
  }
  const door_model::Inclination level =
      FitInclination(model, 0.5, model.TangentialGravity(0.5, {}));
  EXPECT_NEAR(level.pitch, 0.0, 1e-9);
  EXPECT_NEAR(level.roll, 0.0, 1e-9);
}

TEST(FitInclination, AReadingNoCarCouldGiveIsFittedWithinTheLimit) {
  const door_model::SwingDoorModel model;
  const door_model::Inclination fit = FitInclination(model, 0.5, 9.0);  // ~70 deg of roll
  EXPECT_LE(std::abs(fit.pitch), 0.61 + 1e-12);
  EXPECT_LE(std::abs(fit.roll), 0.61 + 1e-12);
}

struct Feed {
  StartupInclination fit;
  std::int64_t stamp_ns = 0;
  // `ms` frames at 1 kHz of a door at `phi` moving at `velocity`, the accelerometer reading
  // what it reads there at rest on a car with `inclination`.
  void Frames(int ms, double phi, double velocity, const door_model::Inclination& inclination) {
    const door_model::SwingDoorModel model;
    for (int i = 0; i < ms; ++i) {
      stamp_ns += 1'000'000;
      fit.Update(stamp_ns, phi, velocity, model.AccelerometerReading(phi, 0.0, inclination));
    }
  }
};

TEST(StartupInclination, FitsOnceTheDoorHasStoodForSettlePlusWindow) {
  const door_model::SwingDoorModel model;
  Feed feed{StartupInclination({.settle = 0.04, .window = 0.02}, model)};
  feed.Frames(60, 0.5, 0.0, Roll(10.0));
  EXPECT_FALSE(feed.fit.has_value()) << "40 ms settling and 20 ms of average not over";
  feed.Frames(1, 0.5, 0.0, Roll(10.0));
  ASSERT_TRUE(feed.fit.has_value());
  EXPECT_NEAR(model.GravityTorque(0.5, feed.fit.value()), model.GravityTorque(0.5, Roll(10.0)),
              1e-6);
  // Kept from then on: a door that moves later does not change it.
  feed.Frames(10, 0.7, 0.3, Roll(0.0));
  EXPECT_NEAR(model.GravityTorque(0.5, feed.fit.value()), model.GravityTorque(0.5, Roll(10.0)),
              1e-6);
  feed.fit.Reset();
  EXPECT_FALSE(feed.fit.has_value());
}

TEST(StartupInclination, MotionUnknownVelocityOrAMissingReadingStartTheWaitAgain) {
  const door_model::SwingDoorModel model;
  Feed feed{StartupInclination({.settle = 0.04, .window = 0.02}, model)};
  feed.Frames(50, 0.5, 0.0, Roll(10.0));
  feed.Frames(1, 0.5, 0.02, Roll(10.0));  // moving: its accelerometer sees r phi_ddot as well
  feed.Frames(59, 0.5, 0.0, Roll(10.0));
  EXPECT_FALSE(feed.fit.has_value());
  feed.fit.Update(feed.stamp_ns += 1'000'000, 0.5, std::nullopt, 0.0);  // velocity not known
  feed.Frames(59, 0.5, 0.0, Roll(10.0));
  EXPECT_FALSE(feed.fit.has_value());
  feed.fit.Update(feed.stamp_ns += 1'000'000, 0.5, 0.0, std::nullopt);  // no reading
  feed.Frames(59, 0.5, 0.0, Roll(10.0));
  EXPECT_FALSE(feed.fit.has_value());
  // Creeping slower than rest_speed but past rest_angle: not one angle any more.
  feed.Frames(1, 0.503, 0.0, Roll(10.0));
  feed.Frames(59, 0.503, 0.0, Roll(10.0));
  EXPECT_FALSE(feed.fit.has_value());
  feed.Frames(2, 0.503, 0.0, Roll(10.0));
  EXPECT_TRUE(feed.fit.has_value());
}

TEST(StartupInclination, RejectsUnusableParameters) {
  EXPECT_EQ(CheckParams(StartupInclinationParams{}), "");
  EXPECT_NE(CheckParams({.window = 0.0}).find("window"), std::string::npos);
  EXPECT_NE(CheckParams({.settle = -1.0}).find("settle"), std::string::npos);
  EXPECT_NE(CheckParams({.rest_speed = 0.0}).find("rest_speed"), std::string::npos);
}

}  // namespace
}  // namespace activedoor::state_estimation
