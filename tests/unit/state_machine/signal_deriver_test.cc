// SignalDeriver: which signals one cycle's inputs raise, in which order, and when FINISH comes.
#include "activedoor/state_machine/signal_deriver.h"

#include <gtest/gtest.h>

#include <vector>

namespace activedoor::state_machine {
namespace {

using P = ModeParameters;

CycleInputs Clean(double time = 1.0) {
  CycleInputs in;
  in.time = time;
  in.position = 0.5;
  in.estimate_valid = true;
  in.estimate_fresh = true;
  in.latch = Latch::kOpen;
  return in;
}

ModeView In(Mode mode, double since = 0.0, std::optional<double> goal = std::nullopt) {
  ModeView v;
  v.mode = mode;
  v.motion_since = since;
  v.goal = goal;
  return v;
}

std::vector<Signal> List(const DerivedSignals& d) {
  return {d.signals.begin(), d.signals.begin() + static_cast<std::ptrdiff_t>(d.count)};
}

TEST(SignalDeriver, CleanInputsAtRestInReadyRaiseNothing) {
  SignalDeriver deriver{P{}};
  const DerivedSignals d = deriver.Derive(Clean(), In(Mode::kReady));
  EXPECT_EQ(d.count, 0u);
  EXPECT_FALSE(d.fault_present);
}

TEST(SignalDeriver, FaultComesFirstAndFromEveryCause) {
  for (int cause = 0; cause < 3; ++cause) {
    SignalDeriver deriver{P{}};
    CycleInputs in = Clean();
    if (cause == 0) in.component_fault = true;
    if (cause == 1) in.estimate_valid = false;
    if (cause == 2) in.estimate_fresh = false;
    in.user_event = UserEvent{Request::kAutoOpen, true, std::nullopt};
    in.touch = true;
    const DerivedSignals d = deriver.Derive(in, In(Mode::kReady));
    EXPECT_TRUE(d.fault_present) << cause;
    EXPECT_EQ(List(d), (std::vector<Signal>{Signal::kFault, Signal::kAO, Signal::kTouch})) << cause;
  }
}

TEST(SignalDeriver, RequestsMapToTheirSignals) {
  struct Case {
    Request request;
    bool active;
    Mode mode;
    std::vector<Signal> expected;
  };
  const Case cases[] = {
      {Request::kAutoOpen, true, Mode::kReady, {Signal::kAO}},
      {Request::kAutoClose, true, Mode::kReady, {Signal::kAC}},
      {Request::kPushOpen, true, Mode::kReady, {Signal::kAPO}},
      {Request::kPushClose, true, Mode::kReady, {Signal::kAPC}},
      {Request::kPushOpen, false, Mode::kAutoPushOpen, {Signal::kRelease}},
      {Request::kPushClose, false, Mode::kAutoPushClose, {Signal::kRelease}},
      {Request::kPushOpen, false, Mode::kAutoPushClose, {}},  // not the button that runs
      {Request::kPushOpen, false, Mode::kReady, {}},
      {Request::kStop, true, Mode::kAutoOpen, {Signal::kStop}},
      {Request::kStop, true, Mode::kSafeState, {Signal::kReset}},
      {Request::kEmergencyStop, true, Mode::kHandMode, {Signal::kEmergency}},
      {Request::kNone, true, Mode::kReady, {}},
  };
  for (const Case& c : cases) {
    P p;
    p.auto_reset = false;
    SignalDeriver deriver{p};
    CycleInputs in = Clean();
    in.velocity = 0.3;  // moving: no FINISH
    in.user_event = UserEvent{c.request, c.active, std::nullopt};
    EXPECT_EQ(List(deriver.Derive(in, In(c.mode))), c.expected)
        << static_cast<int>(c.request) << " in " << ToString(c.mode);
  }
}

TEST(SignalDeriver, TheRequestedTargetTravelsWithAO) {
  SignalDeriver deriver{P{}};
  CycleInputs in = Clean();
  in.user_event = UserEvent{Request::kAutoOpen, true, 0.8};
  EXPECT_EQ(deriver.Derive(in, In(Mode::kReady)).requested_target, 0.8);
}

TEST(SignalDeriver, EmergencyCausesAndTheirPriority) {
  SignalDeriver deriver{P{}};
  CycleInputs in = Clean();
  in.velocity = -0.3;
  in.clamping = ClampLevel::kWarning;
  in.danger = Danger::kStop;
  EXPECT_EQ(deriver.Derive(in, In(Mode::kAutoClose)).emergency_cause, EmergencyCause::kClamping);
  EXPECT_EQ(deriver.Derive(in, In(Mode::kAutoOpen)).emergency_cause, EmergencyCause::kObstacle)
      << "clamping counts only while closing";
  in.user_event = UserEvent{Request::kEmergencyStop, true, std::nullopt};
  EXPECT_EQ(deriver.Derive(in, In(Mode::kAutoClose)).emergency_cause, EmergencyCause::kUser);
  in.user_event.reset();
  EXPECT_EQ(deriver.Derive(in, In(Mode::kRegularStop)).count, 0u)
      << "the collision monitor stops automatic motions only";
  EXPECT_EQ(deriver.Derive(in, In(Mode::kHandMode)).count, 0u);
  in.clamping = ClampLevel::kNone;
  in.danger = Danger::kWarning;
  EXPECT_EQ(deriver.Derive(in, In(Mode::kAutoClose)).count, 0u);
}

TEST(SignalDeriver, AClampingWarningCanBeMadeToStopShort) {
  CycleInputs in = Clean();
  in.velocity = -0.3;
  in.clamping = ClampLevel::kWarning;
  SignalDeriver smooth{P{}};
  EXPECT_EQ(smooth.Derive(in, In(Mode::kAutoClose)).emergency_cause, EmergencyCause::kClamping);
  EXPECT_EQ(smooth.Derive(in, In(Mode::kRegularStop)).count, 0u);
  P p;
  p.clamping_warning_stops_short = true;
  SignalDeriver hard{p};
  EXPECT_EQ(hard.Derive(in, In(Mode::kAutoClose)).emergency_cause, EmergencyCause::kClampingStop);
  EXPECT_EQ(hard.Derive(in, In(Mode::kRegularStop)).emergency_cause, EmergencyCause::kClampingStop);
  in.velocity = 0.0;  // at rest the stop is done: nothing to escalate
  EXPECT_EQ(hard.Derive(in, In(Mode::kRegularStop)).count, 0u);
}

TEST(SignalDeriver, TouchIsTheRisingEdge) {
  SignalDeriver deriver{P{}};
  CycleInputs in = Clean();
  in.velocity = 0.3;
  in.touch = true;
  EXPECT_EQ(List(deriver.Derive(in, In(Mode::kReady))), std::vector<Signal>{Signal::kTouch});
  EXPECT_EQ(deriver.Derive(in, In(Mode::kReady)).count, 0u);
  in.touch = false;
  EXPECT_EQ(deriver.Derive(in, In(Mode::kReady)).count, 0u);
  in.touch = true;
  EXPECT_EQ(List(deriver.Derive(in, In(Mode::kReady))), std::vector<Signal>{Signal::kTouch});
}

// Feeds `mode` at rest from t = 0 (mode entered at `since`) and returns when FINISH first came.
std::optional<double> FinishTime(Mode mode, double since, std::optional<double> goal,
                                 CycleInputs in, P p = {}) {
  SignalDeriver deriver{p};
  for (in.time = 0.0; in.time < 5.0; in.time += 0.001) {
    if (deriver.Derive(in, In(mode, since, goal)).Contains(Signal::kFinish)) return in.time;
  }
  return std::nullopt;
}

TEST(SignalDeriver, StopsFinishAfterTheStandstillDwellCountedFromTheModeEntry) {
  CycleInputs in = Clean();
  in.velocity = 0.5 * P{}.standstill_speed;
  for (Mode m : {Mode::kPushStop, Mode::kRegularStop, Mode::kEmergencyStop}) {
    const auto t = FinishTime(m, 0.3, std::nullopt, in);
    ASSERT_TRUE(t) << ToString(m);
    EXPECT_NEAR(*t, 0.3 + P{}.standstill_dwell, 0.0015) << ToString(m);
  }
  in.velocity = 2.0 * P{}.standstill_speed;
  EXPECT_FALSE(FinishTime(Mode::kRegularStop, 0.0, std::nullopt, in));
  in.velocity = 0.0;
  in.estimate_valid = false;  // an invalid estimate proves no standstill
  EXPECT_FALSE(FinishTime(Mode::kRegularStop, 0.0, std::nullopt, in));
}

TEST(SignalDeriver, AutomaticMotionsFinishAtTheGoalAfterTheDwellOrShortOfItAfterTheStall) {
  CycleInputs in = Clean();
  in.position = 1.2 - 0.5 * P{}.target_tolerance;
  auto t = FinishTime(Mode::kAutoOpen, 0.0, 1.2, in);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, P{}.standstill_dwell, 0.0015);
  in.position = 1.0;
  t = FinishTime(Mode::kAutoOpen, 0.0, 1.2, in);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, P{}.stall_time, 0.0015);
  in.position = 0.003;  // closing: the main latch is the goal, wherever the pot says it is
  in.latch = Latch::kMainLatch;
  t = FinishTime(Mode::kAutoClose, 0.0, 0.0, in);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, P{}.standstill_dwell, 0.0015);
}

TEST(SignalDeriver, AnOpeningWaitingForTheLatchFinishesOnlyAfterTheReleaseTimeout) {
  SignalDeriver deriver{P{}};
  CycleInputs in = Clean();
  in.latch = Latch::kMainLatch;
  ModeView view = In(Mode::kAutoOpen, 0.0, 0.0);
  view.motion_held = true;
  view.held_since = 0.0;
  in.time = P{}.release_timeout - 0.001;
  EXPECT_FALSE(deriver.Derive(in, view).Contains(Signal::kFinish));
  in.time = P{}.release_timeout;
  EXPECT_TRUE(deriver.Derive(in, view).Contains(Signal::kFinish));
}

TEST(SignalDeriver, HandModeFinishesWhenLetGoAndAtRestForTheHandDwell) {
  CycleInputs in = Clean();
  in.touch = true;
  EXPECT_FALSE(FinishTime(Mode::kHandMode, 0.0, std::nullopt, in));
  in.touch = false;
  const auto t = FinishTime(Mode::kHandMode, 0.0, std::nullopt, in);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, P{}.hand_dwell, 0.0015);
}

TEST(SignalDeriver, SafeStateResetsItselfAfterTheResetTimeOfCleanInputs) {
  SignalDeriver deriver{P{}};
  CycleInputs in = Clean(0.0);
  in.component_fault = true;
  EXPECT_FALSE(deriver.Derive(in, In(Mode::kSafeState)).Contains(Signal::kReset));
  in.component_fault = false;
  in.time = 1.0;
  EXPECT_FALSE(deriver.Derive(in, In(Mode::kSafeState)).Contains(Signal::kReset));
  in.time = 1.0 + P{}.reset_time - 0.001;
  EXPECT_FALSE(deriver.Derive(in, In(Mode::kSafeState)).Contains(Signal::kReset));
  in.time = 1.0 + P{}.reset_time;
  EXPECT_TRUE(deriver.Derive(in, In(Mode::kSafeState)).Contains(Signal::kReset));

  P manual;
  manual.auto_reset = false;
  SignalDeriver no_auto{manual};
  for (in.time = 0.0; in.time < 2.0; in.time += 0.01) {
    EXPECT_FALSE(no_auto.Derive(in, In(Mode::kSafeState)).Contains(Signal::kReset));
  }
}

}  // namespace
}  // namespace activedoor::state_machine
