// The emergency bang-bang stop and the tracking-error monitor on their own (thesis 5.2.3.4).
#include <gtest/gtest.h>

#include <limits>

#include "activedoor/motion_control/emergency_stop.h"
#include "activedoor/motion_control/tracking_error_monitor.h"

namespace activedoor::motion_control {
namespace {

TEST(EmergencyStop, FullTorqueAgainstTheMotionThenBrakeLatched) {
  EmergencyStop stop({.torque_limit = 50.0, .standstill_speed = 0.02});
  EXPECT_EQ(stop.Update(-0.6).torque, 50.0) << "closing door: opening torque";
  EXPECT_FALSE(stop.braking());
  EXPECT_EQ(stop.Update(0.3).torque, -50.0) << "opening door: closing torque";
  const EmergencyCommand at_rest = stop.Update(0.01);
  EXPECT_TRUE(at_rest.brake);
  EXPECT_EQ(at_rest.torque, 0.0);
  EXPECT_TRUE(stop.Update(0.05).brake) << "noise above the threshold does not release it";
  stop.Reset();
  EXPECT_FALSE(stop.Update(0.05).brake);
}

TEST(EmergencyStop, BadParametersAreNamed) {
  EXPECT_EQ(ValidateParams(EmergencyStopParams{}), "");
  EXPECT_NE(ValidateParams(EmergencyStopParams{.torque_limit = 0.0}).find("torque_limit"),
            std::string::npos);
  EXPECT_NE(ValidateParams(EmergencyStopParams{.standstill_speed = -1.0}).find("standstill"),
            std::string::npos);
}

TEST(TrackingErrorMonitor, TripsOnlyAfterTheErrorStayedAboveTheThresholdForTheDuration) {
  TrackingErrorMonitor m({.threshold = 0.05, .duration = 0.1});
  double t = 0.0;
  for (; t < 0.1; t += 1e-3) EXPECT_FALSE(m.Update(0.04, t)) << "below the threshold";
  const double start = t;
  for (; t < start + 0.0995; t += 1e-3) EXPECT_FALSE(m.Update(-0.06, t)) << t;
  EXPECT_TRUE(m.Update(0.07, start + 0.101));
  EXPECT_NEAR(m.peak_error(), 0.07, 1e-12);
  EXPECT_NEAR(m.excursion_duration(), 0.101, 1e-9);
  EXPECT_TRUE(m.Update(0.0, start + 0.2)) << "latched";
  m.Reset();
  EXPECT_FALSE(m.tripped());
  EXPECT_FALSE(m.Update(0.0, start + 0.3));
}

TEST(TrackingErrorMonitor, ABriefDipBelowTheThresholdRestartsTheClock) {
  TrackingErrorMonitor m({.threshold = 0.05, .duration = 0.1});
  for (int i = 0; i < 80; ++i) EXPECT_FALSE(m.Update(0.06, i * 1e-3));
  EXPECT_FALSE(m.Update(0.01, 0.080));
  for (int i = 81; i < 170; ++i) EXPECT_FALSE(m.Update(0.06, i * 1e-3)) << i;
  EXPECT_TRUE(m.Update(0.06, 0.182));
}

TEST(TrackingErrorMonitor, NanErrorCountsAsAnExcursion) {
  TrackingErrorMonitor m({.threshold = 0.05, .duration = 0.01});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.Update(nan, 0.0));
  EXPECT_TRUE(m.Update(nan, 0.02));
}

}  // namespace
}  // namespace activedoor::motion_control
