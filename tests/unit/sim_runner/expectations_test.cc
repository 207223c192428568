#include "activedoor/sim/runner/expectations.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace activedoor::sim {
namespace {

// A trace of a door opening at constant speed to `peak` and settling at `final_angle`.
RunTrace Opening(double peak, double final_angle, double phi_obs, double target) {
  RunTrace trace;
  const int auto_open = ModeFromName("AUTO_OPEN");
  for (int i = 0; i <= 3000; ++i) {
    TraceSample s;
    s.t = 0.001 * i;
    s.angle = i < 2000 ? peak * i / 2000.0 : final_angle;
    s.mode = auto_open;
    s.phi_obs = phi_obs;
    s.target = target;
    trace.samples.push_back(s);
  }
  return trace;
}

Expectation Expect(ExpectationKind kind, double value = 0.0) {
  Expectation x;
  x.kind = kind;
  x.value = value;
  return x;
}

ExpectationResult Check(const RunTrace& trace, const Expectation& x) {
  Scenario scenario;
  scenario.expectations = {x};
  auto results = Evaluate(scenario, trace);
  EXPECT_TRUE(results) << results.message();
  return results ? results->at(0) : ExpectationResult{};
}

TEST(OpeningLimit, IsTheSmallerOfTargetAndPhiObsWithTheOvershootTolerance) {
  const Expectation x = Expect(ExpectationKind::kOpeningLimit, 0.0087);
  EXPECT_TRUE(Check(Opening(0.55, 0.55, 0.552, 1.15), x).passed);
  EXPECT_FALSE(Check(Opening(0.562, 0.55, 0.552, 1.15), x).passed) << "overshoot 0.57 deg";
  EXPECT_FALSE(Check(Opening(0.52, 0.52, 0.552, 1.15), x).passed) << "1.8 deg short";
  EXPECT_TRUE(Check(Opening(1.15, 1.15, 1.2, 1.15), x).passed) << "the target limits";
  EXPECT_FALSE(Check(Opening(1.19, 1.19, 1.2, 1.15), x).passed) << "beyond the target";
}

TEST(ModeSequence, NeedsTheModesInOrderWithOthersBetween) {
  RunTrace trace;
  for (const char* m : {"READY", "AUTO_OPEN", "SAFE_STATE", "REGULAR_STOP", "HAND_MODE"}) {
    trace.modes.push_back({.t = 0.0, .from = -1, .to = ModeFromName(m)});
  }
  Expectation x = Expect(ExpectationKind::kModeSequence);
  x.modes = {"AUTO_OPEN", "REGULAR_STOP", "HAND_MODE"};
  EXPECT_TRUE(Check(trace, x).passed);
  x.modes = {"REGULAR_STOP", "AUTO_OPEN"};
  EXPECT_FALSE(Check(trace, x).passed);
}

TEST(LatchSpeed, IsTheClosingSpeedJustBeforeTheCatch) {
  RunTrace trace;
  for (int i = 0; i < 10; ++i) {
    TraceSample s;
    s.t = 0.001 * i;
    s.velocity = -0.3;
    s.latched = i >= 5;
    trace.samples.push_back(s);
  }
  double speed = 0.0;
  double t = 0.0;
  ASSERT_TRUE(LatchingSpeed(trace, speed, t));
  EXPECT_DOUBLE_EQ(speed, 0.3);
  EXPECT_DOUBLE_EQ(t, 0.005);
  Expectation x = Expect(ExpectationKind::kLatchSpeed);
  x.min = 0.1;
  x.max = 0.25;
  EXPECT_FALSE(Check(trace, x).passed);
  x.max = 0.6;
  EXPECT_TRUE(Check(trace, x).passed);
}

// The door under control until a fault at 1 s; the gate blocks `gate_delay_steps` steps and
// the drive one step later.
RunTrace Fault(int gate_delay_steps, bool energised_before = true) {
  RunTrace trace;
  trace.fault_times = {1.0};
  for (int i = 1; i <= 1100; ++i) {
    TraceSample s;
    s.t = 0.001 * i;                   // stamped at the end of the step
    const int steps_after = i - 1001;  // the fault's own step ends at 1.001 s
    s.gate_blocked = steps_after >= gate_delay_steps || !energised_before;
    const bool off = steps_after >= gate_delay_steps + 1 || !energised_before;
    s.drive_enabled = s.brake_released = !off;
    s.drive_torque = off ? 0.0 : 5.0;
    s.mode = steps_after >= gate_delay_steps + 1 ? ModeFromName("SAFE_STATE")
                                                 : ModeFromName("AUTO_OPEN");
    trace.samples.push_back(s);
  }
  return trace;
}

TEST(SafeStateWithin, CountsControlCyclesAndNeedsAnEnergisedDriveBefore) {
  const Expectation x = Expect(ExpectationKind::kSafeStateWithin, 2);
  EXPECT_TRUE(Check(Fault(2), x).passed) << Check(Fault(2), x).measured;
  EXPECT_FALSE(Check(Fault(3), x).passed) << Check(Fault(3), x).measured;
  EXPECT_FALSE(Check(Fault(0, /*energised_before=*/false), x).passed);
}

TEST(SafeStateWithin, InRealTimeAllowsOneStepToSeeTheHalsReaction) {
  const Expectation x = Expect(ExpectationKind::kSafeStateWithin, 2);
  RunTrace late = Fault(3);
  EXPECT_FALSE(Check(late, x).passed) << "in step: 3 cycles are too many";
  late.hal_in_step = false;
  EXPECT_TRUE(Check(late, x).passed) << Check(late, x).measured;
  RunTrace later = Fault(4);
  later.hal_in_step = false;
  EXPECT_FALSE(Check(later, x).passed) << "one step of observation, not two";
}

TEST(SafeStateWithin, TheDrivesSafeFrameTimesTheGateWhenItsStatusComesLater) {
  const Expectation x = Expect(ExpectationKind::kSafeStateWithin, 2);
  RunTrace trace = Fault(1);  // drive off 2 steps after the fault
  for (TraceSample& s : trace.samples) {
    if (s.t < 1.001 + 0.0045) s.gate_blocked = false;  // actuator_status seen only at step 4
  }
  EXPECT_TRUE(Check(trace, x).passed)
      << "the drive went off within 2 cycles: " << Check(trace, x).measured;
  RunTrace late = Fault(3);
  for (TraceSample& s : late.samples) s.gate_blocked = false;
  EXPECT_FALSE(Check(late, x).passed) << "a gate that never reports blocked fails";
}

TEST(AngleDrift, IsMeasuredFromTheAngleAtItsStartTime) {
  RunTrace trace = Opening(0.6, 0.6, 1.2, 1.15);
  Expectation x = Expect(ExpectationKind::kAngleDrift, 0.01);
  x.by = 2.5;
  EXPECT_TRUE(Check(trace, x).passed);
  trace.samples.back().angle = 0.62;
  EXPECT_FALSE(Check(trace, x).passed);
}

// An obstacle moving away: the world's phi_obs steps from 0.5 to 0.9 rad at t = 1 s (one of
// its 100 ms refreshes), and the door, in AUTO_OPEN towards 1.15 rad, follows it: up to 0.5 rad
// by 1 s, then on to 0.9 rad by 2 s. The door never passes the phi_obs in force, though it
// ends far beyond the smallest phi_obs ever published. `stop` < 0.9: the door stops there.
RunTrace ObstacleMovingAway(double stop = 0.9) {
  RunTrace trace;
  for (int i = 0; i <= 3000; ++i) {
    TraceSample s;
    s.t = 0.001 * i;
    s.phi_obs = s.t < 1.0 ? 0.5 : 0.9;
    s.angle = std::min(s.t < 1.0 ? 0.5 * s.t : 0.5 + 0.4 * std::min(s.t - 1.0, 1.0), stop);
    s.mode = ModeFromName("AUTO_OPEN");
    s.target = 1.15;
    trace.samples.push_back(s);
  }
  return trace;
}

TEST(WithinPhiObs, ComparesWithThePhiObsInForceNotTheSmallestEver) {
  const ExpectationResult r = Check(ObstacleMovingAway(), Expect(ExpectationKind::kWithinPhiObs));
  EXPECT_TRUE(r.passed) << r.measured;
}

TEST(OpeningLimit, FollowsAPhiObsThatGrowsAndEndsAtTheLimitInForce) {
  const Expectation x = Expect(ExpectationKind::kOpeningLimit, 0.0087);
  const ExpectationResult followed = Check(ObstacleMovingAway(), x);
  EXPECT_TRUE(followed.passed) << followed.measured;
  const ExpectationResult stuck = Check(ObstacleMovingAway(0.5), x);
  EXPECT_FALSE(stuck.passed) << "stopped 0.4 rad short of the limit in force: " << stuck.measured;
}

// An obstacle coming closer: phi_obs drops from 0.9 to 0.5 rad at t = 1 s while the door stands
// at 0.6 rad; it is back at 0.5 rad `after` seconds later. The stack may act on the old value
// for kPhiObsReactionDelay (100 ms refresh + 10 ms collision_state period + 1 ms control cycle),
// so the door may stay beyond the new value that long, and no longer.
RunTrace ObstacleComingCloser(double after) {
  RunTrace trace;
  for (int i = 0; i <= 2000; ++i) {
    TraceSample s;
    s.t = 0.001 * i;
    s.phi_obs = s.t < 1.0 ? 0.9 : 0.5;
    s.angle = s.t < 1.0 + after ? 0.6 : 0.5;
    trace.samples.push_back(s);
  }
  return trace;
}

TEST(WithinPhiObs, AllowsTheReactionDelayAfterPhiObsDropsAndNoMore) {
  const Expectation x = Expect(ExpectationKind::kWithinPhiObs);
  ASSERT_NEAR(kPhiObsReactionDelay, 0.111, 1e-12);
  const ExpectationResult in_time = Check(ObstacleComingCloser(kPhiObsReactionDelay - 0.002), x);
  EXPECT_TRUE(in_time.passed) << in_time.measured;
  const ExpectationResult late = Check(ObstacleComingCloser(kPhiObsReactionDelay + 0.002), x);
  EXPECT_FALSE(late.passed) << late.measured;
}

// A runner judges only what its trace describes: a two-DOF scene is an error, not a failed
// final_joints.
TEST(Evaluate, ATwoDofSceneIsAnErrorNotAFailedExpectation) {
  Scenario scenario;
  scenario.file = "tld.yaml";
  scenario.door.kind = DoorKind::kTwoLink;
  scenario.expectations = {Expect(ExpectationKind::kFinalJoints)};
  auto results = Evaluate(scenario, Opening(0.5, 0.5, 1.2, 1.15));
  ASSERT_FALSE(results) << "got " << results->size() << " results";
  EXPECT_NE(results.message().find("tld.yaml: door type two_link"), std::string::npos)
      << results.message();
}

}  // namespace
}  // namespace activedoor::sim
