#include "activedoor/sim/runner/expectations.h"

#include <gtest/gtest.h>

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
  return Evaluate(scenario, trace).at(0);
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

}  // namespace
}  // namespace activedoor::sim
