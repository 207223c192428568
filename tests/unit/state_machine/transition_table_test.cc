// The transition table, row by row: every row fires from its mode on its signal when its guard
// holds and nothing earlier in the table claims the pair, and does not fire when its guard fails.
// Pairs without a row leave the mode unchanged.
#include "activedoor/state_machine/transition_table.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "activedoor/state_machine/door_state_machine.h"

namespace activedoor::state_machine {
namespace {

// A context in which every guard is false except `guard`.
GuardContext OnlyGuardHolds(Guard guard) {
  GuardContext c;
  c.touch = guard == Guard::kTouchOn;
  c.latched = guard != Guard::kNotLatched;
  c.fault_present = guard != Guard::kFaultCleared;
  c.emergency_cause = guard == Guard::kClamping       ? EmergencyCause::kClamping
                      : guard == Guard::kClampingStop ? EmergencyCause::kClampingStop
                      : guard == Guard::kObstacle     ? EmergencyCause::kObstacle
                                                      : EmergencyCause::kUser;
  c.reverse_armed = guard == Guard::kReverseArmed;
  return c;
}

// The same with the guard itself false (for kNone there is nothing to falsify).
GuardContext GuardFails(Guard guard) {
  GuardContext c = OnlyGuardHolds(Guard::kNone);
  if (guard == Guard::kNotLatched) c.latched = true;
  if (guard == Guard::kFaultCleared) c.fault_present = true;
  return c;
}

// The table as specified (Tab. 5.4 / Fig. 5.17 plus SAFE_STATE and the decisions documented in
// transition_table.h), written out independently of kTransitionTable so that a changed row
// fails its own test: "FROM SIGNAL [guard] -> TO (effect)".
const std::vector<std::string> kSpecified = {
    "READY AO -> AUTO_OPEN",
    "READY AC [not latched] -> AUTO_CLOSE",
    "READY APO -> AUTO_PUSH_OPEN",
    "READY APC [not latched] -> AUTO_PUSH_CLOSE",
    "READY TOUCH -> HAND_MODE",
    "READY FAULT -> SAFE_STATE",
    "AUTO_OPEN AO -> REGULAR_STOP",
    "AUTO_OPEN AC -> REGULAR_STOP",
    "AUTO_OPEN APO -> REGULAR_STOP",
    "AUTO_OPEN APC -> REGULAR_STOP",
    "AUTO_OPEN STOP -> REGULAR_STOP",
    "AUTO_OPEN TOUCH -> REGULAR_STOP",
    "AUTO_OPEN EMERGENCY [obstacle] -> REGULAR_STOP",
    "AUTO_OPEN EMERGENCY -> EMERGENCY_STOP",
    "AUTO_OPEN FINISH -> READY",
    "AUTO_OPEN FAULT -> SAFE_STATE",
    "AUTO_CLOSE AO -> REGULAR_STOP",
    "AUTO_CLOSE AC -> REGULAR_STOP",
    "AUTO_CLOSE APO -> REGULAR_STOP",
    "AUTO_CLOSE APC -> REGULAR_STOP",
    "AUTO_CLOSE STOP -> REGULAR_STOP",
    "AUTO_CLOSE TOUCH -> REGULAR_STOP",
    "AUTO_CLOSE EMERGENCY [clamping stop] -> EMERGENCY_STOP (arm reverse)",
    "AUTO_CLOSE EMERGENCY [clamping] -> REGULAR_STOP (arm reverse)",
    "AUTO_CLOSE EMERGENCY -> EMERGENCY_STOP",
    "AUTO_CLOSE FINISH -> READY",
    "AUTO_CLOSE FAULT -> SAFE_STATE",
    "AUTO_PUSH_OPEN RELEASE -> PUSH_STOP",
    "AUTO_PUSH_OPEN AO -> REGULAR_STOP",
    "AUTO_PUSH_OPEN AC -> REGULAR_STOP",
    "AUTO_PUSH_OPEN APC -> REGULAR_STOP",
    "AUTO_PUSH_OPEN STOP -> REGULAR_STOP",
    "AUTO_PUSH_OPEN TOUCH -> REGULAR_STOP",
    "AUTO_PUSH_OPEN EMERGENCY [obstacle] -> REGULAR_STOP",
    "AUTO_PUSH_OPEN EMERGENCY -> EMERGENCY_STOP",
    "AUTO_PUSH_OPEN FINISH -> READY",
    "AUTO_PUSH_OPEN FAULT -> SAFE_STATE",
    "AUTO_PUSH_CLOSE RELEASE -> PUSH_STOP",
    "AUTO_PUSH_CLOSE AO -> REGULAR_STOP",
    "AUTO_PUSH_CLOSE AC -> REGULAR_STOP",
    "AUTO_PUSH_CLOSE APO -> REGULAR_STOP",
    "AUTO_PUSH_CLOSE STOP -> REGULAR_STOP",
    "AUTO_PUSH_CLOSE TOUCH -> REGULAR_STOP",
    "AUTO_PUSH_CLOSE EMERGENCY [clamping stop] -> EMERGENCY_STOP (arm reverse)",
    "AUTO_PUSH_CLOSE EMERGENCY [clamping] -> REGULAR_STOP (arm reverse)",
    "AUTO_PUSH_CLOSE EMERGENCY -> EMERGENCY_STOP",
    "AUTO_PUSH_CLOSE FINISH -> READY",
    "AUTO_PUSH_CLOSE FAULT -> SAFE_STATE",
    "PUSH_STOP FINISH [touch on] -> HAND_MODE",
    "PUSH_STOP FINISH -> READY",
    "PUSH_STOP EMERGENCY [clamping stop] -> EMERGENCY_STOP (arm reverse)",
    "PUSH_STOP EMERGENCY -> EMERGENCY_STOP",
    "PUSH_STOP FAULT -> SAFE_STATE",
    "REGULAR_STOP FINISH [reverse armed] -> AUTO_OPEN (reverse)",
    "REGULAR_STOP FINISH [touch on] -> HAND_MODE",
    "REGULAR_STOP FINISH -> READY",
    "REGULAR_STOP EMERGENCY [clamping stop] -> EMERGENCY_STOP (arm reverse)",
    "REGULAR_STOP EMERGENCY -> EMERGENCY_STOP",
    "REGULAR_STOP FAULT -> SAFE_STATE",
    "EMERGENCY_STOP FINISH [reverse armed] -> AUTO_OPEN (reverse)",
    "EMERGENCY_STOP FINISH -> READY",
    "EMERGENCY_STOP FAULT -> SAFE_STATE",
    "HAND_MODE AO -> AUTO_OPEN",
    "HAND_MODE AC [not latched] -> AUTO_CLOSE",
    "HAND_MODE APO -> AUTO_PUSH_OPEN",
    "HAND_MODE APC [not latched] -> AUTO_PUSH_CLOSE",
    "HAND_MODE EMERGENCY -> EMERGENCY_STOP",
    "HAND_MODE FINISH -> READY",
    "HAND_MODE FAULT -> SAFE_STATE",
    "SAFE_STATE RESET [fault cleared] -> READY",
};

std::string_view EffectText(Effect e) {
  switch (e) {
    case Effect::kNone:
      return "";
    case Effect::kArmReverse:
      return "arm reverse";
    case Effect::kReverse:
      return "reverse";
  }
  return "?";
}

std::string Render(const Transition& row) {
  std::string text = std::string(ToString(row.from)) + " " + std::string(ToString(row.signal));
  if (row.guard != Guard::kNone) text += " [" + std::string(ToString(row.guard)) + "]";
  text += " -> " + std::string(ToString(row.to));
  if (row.effect != Effect::kNone) text += " (" + std::string(EffectText(row.effect)) + ")";
  return text;
}

std::string RowName(const Transition& row) {
  std::string name = std::string(ToString(row.from)) + "_" + std::string(ToString(row.signal));
  if (row.guard != Guard::kNone) name += "_" + std::string(ToString(row.guard));
  for (char& ch : name) {
    if (ch == ' ') ch = '_';
  }
  return name;
}

class EveryRow : public ::testing::TestWithParam<std::size_t> {
 protected:
  const Transition& row() const { return kTransitionTable[GetParam()]; }
};

TEST_P(EveryRow, IsTheSpecifiedRow) {
  ASSERT_LT(GetParam(), kSpecified.size());
  EXPECT_EQ(Render(row()), kSpecified[GetParam()]);
}

TEST_P(EveryRow, FiresFromItsModeOnItsSignalWhenItsGuardHolds) {
  DoorStateMachine machine(row().from);
  const Transition* fired = machine.Fire(row().signal, OnlyGuardHolds(row().guard));
  ASSERT_EQ(fired, &row()) << "another row claims " << RowName(row()) << ": "
                           << (fired ? RowName(*fired) : std::string("none"));
  EXPECT_EQ(machine.mode(), row().to);
  EXPECT_FALSE(row().why.empty());
}

TEST_P(EveryRow, IsNotASelfLoop) { EXPECT_NE(row().from, row().to) << RowName(row()); }

std::string TestName(const ::testing::TestParamInfo<std::size_t>& param_info) {
  return std::to_string(param_info.param) + "_" + RowName(kTransitionTable[param_info.param]);
}

INSTANTIATE_TEST_SUITE_P(TransitionTable, EveryRow,
                         ::testing::Range<std::size_t>(0, kTransitionTable.size()), TestName);

class EveryGuardedRow : public EveryRow {};

TEST_P(EveryGuardedRow, DoesNotFireWhenItsGuardFails) {
  ASSERT_NE(row().guard, Guard::kNone);
  const Transition* fired =
      DoorStateMachine::Find(row().from, row().signal, GuardFails(row().guard));
  EXPECT_NE(fired, &row());
}

std::vector<std::size_t> GuardedRows() {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < kTransitionTable.size(); ++i) {
    if (kTransitionTable[i].guard != Guard::kNone) rows.push_back(i);
  }
  return rows;
}

INSTANTIATE_TEST_SUITE_P(TransitionTable, EveryGuardedRow, ::testing::ValuesIn(GuardedRows()),
                         TestName);

TEST(TransitionTable, HasExactlyTheSpecifiedRows) {
  EXPECT_EQ(kTransitionTable.size(), kSpecified.size());
}

TEST(TransitionTable, EveryModeButSafeStateGoesToSafeStateOnFault) {
  for (int m = 0; m < kModeCount; ++m) {
    const Mode mode = static_cast<Mode>(m);
    DoorStateMachine machine(mode);
    machine.Fire(Signal::kFault, {});
    EXPECT_EQ(machine.mode(), Mode::kSafeState) << ToString(mode);
  }
}

TEST(TransitionTable, SafeStateIsLeftOnlyByResetWithTheFaultGone) {
  GuardContext faulty;
  faulty.fault_present = true;
  faulty.touch = true;
  for (int s = 0; s < kSignalCount; ++s) {
    DoorStateMachine machine(Mode::kSafeState);
    EXPECT_EQ(machine.Fire(static_cast<Signal>(s), faulty), nullptr)
        << ToString(static_cast<Signal>(s));
    EXPECT_EQ(machine.mode(), Mode::kSafeState);
  }
  for (int s = 0; s < kSignalCount; ++s) {
    const Signal signal = static_cast<Signal>(s);
    DoorStateMachine machine(Mode::kSafeState);
    machine.Fire(signal, GuardContext{});
    EXPECT_EQ(machine.mode(), signal == Signal::kReset ? Mode::kReady : Mode::kSafeState)
        << ToString(signal);
  }
}

TEST(TransitionTable, SignalsWithoutARowLeaveTheModeUnchanged) {
  struct Case {
    Mode mode;
    Signal signal;
  };
  const Case cases[] = {
      {Mode::kReady, Signal::kFinish},
      {Mode::kReady, Signal::kRelease},
      {Mode::kReady, Signal::kEmergency},
      {Mode::kReady, Signal::kReset},
      {Mode::kReady, Signal::kStop},
      {Mode::kAutoOpen, Signal::kRelease},
      {Mode::kAutoOpen, Signal::kReset},
      {Mode::kAutoClose, Signal::kRelease},
      {Mode::kAutoPushOpen, Signal::kAPO},
      {Mode::kAutoPushClose, Signal::kAPC},
      {Mode::kPushStop, Signal::kAO},
      {Mode::kPushStop, Signal::kAPO},
      {Mode::kPushStop, Signal::kTouch},
      {Mode::kRegularStop, Signal::kAO},
      {Mode::kRegularStop, Signal::kAC},
      {Mode::kRegularStop, Signal::kTouch},
      {Mode::kEmergencyStop, Signal::kAO},
      {Mode::kEmergencyStop, Signal::kTouch},
      {Mode::kEmergencyStop, Signal::kEmergency},
      {Mode::kHandMode, Signal::kTouch},
      {Mode::kHandMode, Signal::kRelease},
      {Mode::kHandMode, Signal::kStop},
  };
  GuardContext context;
  context.touch = true;
  context.emergency_cause = EmergencyCause::kUser;
  for (const Case& c : cases) {
    DoorStateMachine machine(c.mode);
    EXPECT_EQ(machine.Fire(c.signal, context), nullptr)
        << ToString(c.mode) << " " << ToString(c.signal);
    EXPECT_EQ(machine.mode(), c.mode);
  }
}

TEST(TransitionTable, TheReversalAfterClampingBeatsAHandStillOnTheDoor) {
  GuardContext context;
  context.touch = true;  // the trapped hand may well touch the door
  context.reverse_armed = true;
  DoorStateMachine machine(Mode::kRegularStop);
  machine.Fire(Signal::kFinish, context);
  EXPECT_EQ(machine.mode(), Mode::kAutoOpen);
}

TEST(TransitionTable, AUsersEmergencyStopCancelsTheReversal) {
  GuardContext context;
  context.emergency_cause = EmergencyCause::kUser;
  DoorStateMachine machine(Mode::kRegularStop);
  const Transition* row = machine.Fire(Signal::kEmergency, context);
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->effect, Effect::kNone) << "the reversal is not re-armed";
  context.reverse_armed = false;
  machine.Fire(Signal::kFinish, context);
  EXPECT_EQ(machine.mode(), Mode::kReady);
}

TEST(TransitionTable, ClosingRequestsDoNothingOnALatchedDoor) {
  GuardContext latched;
  latched.latched = true;
  for (Mode mode : {Mode::kReady, Mode::kHandMode}) {
    for (Signal signal : {Signal::kAC, Signal::kAPC}) {
      DoorStateMachine machine(mode);
      EXPECT_EQ(machine.Fire(signal, latched), nullptr);
      EXPECT_EQ(machine.mode(), mode);
    }
  }
}

TEST(TransitionTable, EveryNewTriggerDuringAnAutomaticMotionIsARegularStop) {
  for (Mode mode : {Mode::kAutoOpen, Mode::kAutoClose, Mode::kAutoPushOpen, Mode::kAutoPushClose}) {
    std::set<Signal> triggers = {Signal::kAO,  Signal::kAC,   Signal::kAPO,
                                 Signal::kAPC, Signal::kStop, Signal::kTouch};
    if (mode == Mode::kAutoPushOpen) triggers.erase(Signal::kAPO);  // already held
    if (mode == Mode::kAutoPushClose) triggers.erase(Signal::kAPC);
    for (Signal signal : triggers) {
      DoorStateMachine machine(mode);
      machine.Fire(signal, GuardContext{});
      EXPECT_EQ(machine.mode(), Mode::kRegularStop) << ToString(mode) << " " << ToString(signal);
    }
  }
}

TEST(TransitionTable, EmergencyFromEveryMovingModeStopsShort) {
  GuardContext user;
  user.emergency_cause = EmergencyCause::kUser;
  for (Mode mode : {Mode::kAutoOpen, Mode::kAutoClose, Mode::kAutoPushOpen, Mode::kAutoPushClose,
                    Mode::kPushStop, Mode::kRegularStop, Mode::kHandMode}) {
    DoorStateMachine machine(mode);
    machine.Fire(Signal::kEmergency, user);
    EXPECT_EQ(machine.mode(), Mode::kEmergencyStop) << ToString(mode);
  }
}

TEST(TransitionTable, LawOfEveryModeFollowsTheContract) {
  EXPECT_EQ(LawFor(Mode::kReady), ControlLaw::kImpedanceControl);
  EXPECT_EQ(LawFor(Mode::kHandMode), ControlLaw::kImpedanceControl);
  for (Mode mode : {Mode::kAutoOpen, Mode::kAutoClose, Mode::kAutoPushOpen, Mode::kAutoPushClose,
                    Mode::kPushStop, Mode::kRegularStop}) {
    EXPECT_EQ(LawFor(mode), ControlLaw::kMotionControl) << ToString(mode);
  }
  EXPECT_EQ(LawFor(Mode::kEmergencyStop), ControlLaw::kEmergencyBrake);
  EXPECT_EQ(LawFor(Mode::kSafeState), ControlLaw::kNone);
}

}  // namespace
}  // namespace activedoor::state_machine
