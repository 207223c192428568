// The important sequences of the door's discrete state control on SimpleDoor: the thesis's
// example (AO, TOUCH, Regular Stop, Hand Mode), stop and reverse on clamping, the safe state
// and its reset, the lock's release before an opening and the cinch at pre-latch.
#include "activedoor/state_machine/door_mode_logic.h"

#include <gtest/gtest.h>

#include "simple_door.h"

namespace activedoor::state_machine {
namespace {

using testing::SimpleDoor;
using P = ModeParameters;

// A door that left SAFE_STATE: clean inputs for reset_time, then READY.
SimpleDoor ReadyDoor(double position = 0.5, P p = {}) {
  SimpleDoor door(p, position);
  EXPECT_TRUE(door.RunUntilMode(Mode::kReady, 1.0));
  door.transitions.clear();
  return door;
}

TEST(DoorModeLogic, StartsInSafeStateAndResetsItselfOnceTheInputsAreClean) {
  SimpleDoor door;
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  door.in.estimate_valid = false;
  door.RunFor(1.0);
  EXPECT_EQ(door.mode(), Mode::kSafeState) << "an invalid estimate keeps the door safe";
  door.in.estimate_valid = true;
  door.RunFor(P{}.reset_time - 0.01);
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  EXPECT_TRUE(door.RunUntilMode(Mode::kReady, 0.02));
  EXPECT_EQ(door.transitions.back().signal, Signal::kReset);
  EXPECT_EQ(door.out().law, ControlLaw::kImpedanceControl);
}

TEST(DoorModeLogic, AutoOpenReachesTheFullOpeningAndFinishesIntoReady) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoOpen);
  EXPECT_EQ(door.out().law, ControlLaw::kMotionControl);
  ASSERT_TRUE(door.out().goal);
  EXPECT_DOUBLE_EQ(*door.out().goal, 1.2);
  EXPECT_EQ(door.out().lock, LockAction::kNone);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 5.0));
  EXPECT_NEAR(door.in.position, 1.2, P{}.target_tolerance);
  EXPECT_EQ(door.transitions.back().signal, Signal::kFinish);
  EXPECT_FALSE(door.out().goal) << "no automatic goal at rest";
}

TEST(DoorModeLogic, AutoOpenGoalIsTheRequestBoundedByTheFullOpeningAndTheStart) {
  {
    SimpleDoor door = ReadyDoor(0.3);
    door.Request(Request::kAutoOpen, 0.7);
    door.Step();
    EXPECT_DOUBLE_EQ(*door.out().goal, 0.7);
  }
  {
    SimpleDoor door = ReadyDoor(0.3);
    door.Request(Request::kAutoOpen, 3.0);
    door.Step();
    EXPECT_DOUBLE_EQ(*door.out().goal, 1.2);
  }
  {
    SimpleDoor door = ReadyDoor(0.8);
    door.Request(Request::kAutoOpen, 0.4);  // an opening never closes the door
    door.Step();
    EXPECT_NEAR(*door.out().goal, 0.8, 1e-12);
    EXPECT_TRUE(door.RunUntilMode(Mode::kReady, 0.5));
    EXPECT_NEAR(door.in.position, 0.8, 1e-9);
  }
}

// Thesis 5.2.3.1: AO -> Auto Open; TOUCH -> Regular Stop; FINISH with TOUCH still on -> Hand Mode.
TEST(DoorModeLogic, TouchDuringAutoOpenStopsRegularlyThenHandModeWhileStillTouched) {
  SimpleDoor door = ReadyDoor(0.2);
  door.Request(Request::kAutoOpen);
  door.RunFor(0.5);
  ASSERT_EQ(door.mode(), Mode::kAutoOpen);
  ASSERT_GT(door.in.velocity, 0.3);
  door.in.touch = true;
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kRegularStop);
  EXPECT_EQ(door.transitions.back().signal, Signal::kTouch);
  EXPECT_EQ(door.out().law, ControlLaw::kMotionControl);
  ASSERT_TRUE(door.RunUntilMode(Mode::kHandMode, 2.0));
  EXPECT_EQ(door.transitions.back().from, Mode::kRegularStop);
  EXPECT_EQ(door.transitions.back().signal, Signal::kFinish);
  EXPECT_LT(std::abs(door.in.velocity), P{}.standstill_speed);
  EXPECT_EQ(door.out().law, ControlLaw::kImpedanceControl);
  EXPECT_EQ(door.Path(), (std::vector<Mode>{Mode::kAutoOpen, Mode::kRegularStop, Mode::kHandMode}));

  // The user swings the door by hand, lets go: READY after the hand dwell at rest, not before.
  door.hand_velocity = 0.4;
  door.RunFor(0.5);
  EXPECT_EQ(door.mode(), Mode::kHandMode);
  door.hand_velocity.reset();
  door.in.touch = false;
  door.RunFor(P{}.hand_dwell);
  EXPECT_EQ(door.mode(), Mode::kHandMode) << "the door needs a moment to come to rest first";
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 0.5));
  EXPECT_EQ(door.transitions.back().signal, Signal::kFinish);
}

TEST(DoorModeLogic, RegularStopWithoutTouchFinishesIntoReady) {
  SimpleDoor door = ReadyDoor(1.0);
  door.Request(Request::kAutoClose);
  door.RunFor(0.4);
  door.Request(Request::kAutoClose);  // pressed again
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kRegularStop);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 2.0));
  EXPECT_EQ(door.Path(), (std::vector<Mode>{Mode::kAutoClose, Mode::kRegularStop, Mode::kReady}));
}

// Clamping while closing: stop, then reverse by reverse_distance from where the door came to rest.
TEST(DoorModeLogic, ClampingDuringAutoCloseStopsAndReverses) {
  SimpleDoor door = ReadyDoor(0.9);
  door.Request(Request::kAutoClose);
  door.RunFor(0.8);
  ASSERT_EQ(door.mode(), Mode::kAutoClose);
  ASSERT_LT(door.in.velocity, -0.3);
  door.in.clamping = ClampLevel::kWarning;
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kRegularStop);
  EXPECT_EQ(door.transitions.back().signal, Signal::kEmergency);
  ASSERT_TRUE(door.RunUntilMode(Mode::kAutoOpen, 2.0));
  const double rest = door.in.position;
  ASSERT_TRUE(door.out().goal);
  EXPECT_NEAR(*door.out().goal, rest + P{}.reverse_distance, 1e-4);
  EXPECT_EQ(door.out().lock, LockAction::kNone) << "no cinch while a body part is trapped";
  door.in.clamping = ClampLevel::kNone;
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 3.0));
  EXPECT_NEAR(door.in.position, rest + P{}.reverse_distance, P{}.target_tolerance);
  EXPECT_EQ(door.Path(), (std::vector<Mode>{Mode::kAutoClose, Mode::kRegularStop, Mode::kAutoOpen,
                                            Mode::kReady}));
}

TEST(DoorModeLogic, ClampingStopDuringPushCloseStopsShortAndReverses) {
  SimpleDoor door = ReadyDoor(0.9);
  door.Request(Request::kPushClose, std::nullopt, true);
  door.RunFor(0.5);
  ASSERT_EQ(door.mode(), Mode::kAutoPushClose);
  door.in.clamping = ClampLevel::kStop;
  ASSERT_TRUE(door.RunUntilMode(Mode::kAutoOpen, 2.0));
  EXPECT_EQ(door.Path(),
            (std::vector<Mode>{Mode::kAutoPushClose, Mode::kEmergencyStop, Mode::kAutoOpen}));
}

// The warning came too late for a smooth stop: the STOP level while the door still closes
// escalates to the emergency brake, and the reversal follows all the same.
TEST(DoorModeLogic, ClampingStopDuringTheRegularStopBrakesShortAndStillReverses) {
  SimpleDoor door = ReadyDoor(0.9);
  door.Request(Request::kAutoClose);
  door.RunFor(0.8);
  door.in.clamping = ClampLevel::kWarning;
  door.RunFor(0.05);
  ASSERT_EQ(door.mode(), Mode::kRegularStop);
  ASSERT_LT(door.in.velocity, -0.3);
  door.in.clamping = ClampLevel::kStop;
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kEmergencyStop);
  EXPECT_EQ(door.out().law, ControlLaw::kEmergencyBrake);
  ASSERT_TRUE(door.RunUntilMode(Mode::kAutoOpen, 1.0));
  const double rest = door.in.position;
  EXPECT_NEAR(*door.out().goal, rest + P{}.reverse_distance, 1e-4);
  EXPECT_EQ(door.Path(), (std::vector<Mode>{Mode::kAutoClose, Mode::kRegularStop,
                                            Mode::kEmergencyStop, Mode::kAutoOpen}));
}

TEST(DoorModeLogic, AClampingStopOnceTheDoorStandsDoesNotEscalate) {
  SimpleDoor door = ReadyDoor(0.9);
  door.Request(Request::kAutoClose);
  door.RunFor(0.8);
  door.in.clamping = ClampLevel::kWarning;
  ASSERT_TRUE(door.RunUntil([&] { return std::abs(door.in.velocity) < 0.01; }, 1.0));
  door.in.clamping = ClampLevel::kStop;
  ASSERT_TRUE(door.RunUntilMode(Mode::kAutoOpen, 1.0));
  EXPECT_EQ(door.Path(),
            (std::vector<Mode>{Mode::kAutoClose, Mode::kRegularStop, Mode::kAutoOpen}));
}

TEST(DoorModeLogic, ClampingWhileOpeningIsIgnored) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kAutoOpen);
  door.in.clamping = ClampLevel::kStop;
  door.RunFor(0.5);
  EXPECT_EQ(door.mode(), Mode::kAutoOpen);
}

TEST(DoorModeLogic, ACollisionWhileClosingStopsShortWhileOpeningItStopsRegularly) {
  {
    SimpleDoor door = ReadyDoor(0.9);
    door.Request(Request::kAutoClose);
    door.RunFor(0.5);
    door.in.danger = Danger::kStop;
    door.Step();
    EXPECT_EQ(door.mode(), Mode::kEmergencyStop);
    EXPECT_EQ(door.out().law, ControlLaw::kEmergencyBrake);
    door.in.danger = Danger::kNone;
    ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 1.0));
  }
  {
    SimpleDoor door = ReadyDoor(0.3);
    door.Request(Request::kAutoOpen);
    door.RunFor(0.5);
    door.in.danger = Danger::kCollision;
    door.Step();
    EXPECT_EQ(door.mode(), Mode::kRegularStop);
  }
  {
    SimpleDoor door = ReadyDoor(0.3);  // a warning is motion control's business (phi_obs)
    door.Request(Request::kAutoOpen);
    door.in.danger = Danger::kWarning;
    door.RunFor(0.5);
    EXPECT_EQ(door.mode(), Mode::kAutoOpen);
  }
}

TEST(DoorModeLogic, UserEmergencyStopDuringAutoOpenBrakesThenReady) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kAutoOpen);
  door.RunFor(0.6);
  door.Request(Request::kEmergencyStop);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kEmergencyStop);
  EXPECT_EQ(door.out().law, ControlLaw::kEmergencyBrake);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 1.0));
}

TEST(DoorModeLogic, AnAutomaticMotionHeldShortOfItsGoalFinishesAfterTheStallTime) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kAutoOpen);
  door.RunFor(0.5);
  // Motion control holds the door at phi_obs, short of the goal: from here on it stands.
  DoorModeLogic& logic = door.logic;
  CycleInputs in = door.in;
  in.velocity = 0.0;
  const double standing_since = in.time;
  while (in.time < standing_since + P{}.stall_time - 0.002) {
    ASSERT_FALSE(logic.Step(in).transition) << "at " << in.time - standing_since << " s";
    in.time += SimpleDoor::kDt;
  }
  EXPECT_EQ(logic.mode(), Mode::kAutoOpen);
  in.time = standing_since + P{}.stall_time;
  const CycleResult r = logic.Step(in);
  ASSERT_TRUE(r.transition);
  EXPECT_EQ(r.transition->signal, Signal::kFinish);
  EXPECT_EQ(logic.mode(), Mode::kReady);
}

TEST(DoorModeLogic, PushOpenMovesWhileHeldAndStopsOnRelease) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kPushOpen, std::nullopt, true);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoPushOpen);
  EXPECT_DOUBLE_EQ(*door.out().goal, 1.2);
  door.RunFor(0.5);
  EXPECT_GT(door.in.position, 0.35);
  door.Request(Request::kPushOpen, std::nullopt, false);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kPushStop);
  EXPECT_EQ(door.transitions.back().signal, Signal::kRelease);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 2.0));
}

TEST(DoorModeLogic, ReleasingTheOtherPushButtonDoesNotStopThePush) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kPushOpen, std::nullopt, true);
  door.Step();
  door.Request(Request::kPushClose, std::nullopt, false);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoPushOpen);
}

TEST(DoorModeLogic, FaultFromAnyModeGoesToSafeStateAndResetsOnlyOnceItIsGone) {
  SimpleDoor door = ReadyDoor(0.3);
  door.Request(Request::kAutoOpen);
  door.RunFor(0.3);
  door.in.component_fault = true;
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  EXPECT_EQ(door.out().law, ControlLaw::kNone);
  EXPECT_FALSE(door.out().goal);
  EXPECT_EQ(door.transitions.back().signal, Signal::kFault);
  door.Request(Request::kStop);  // a reset request while the fault lasts does nothing
  door.RunFor(1.0);
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  door.Request(Request::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  door.in.component_fault = false;
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, P{}.recovery_time + 0.002));
  EXPECT_EQ(door.transitions.back().signal, Signal::kReset);
}

// The safe state latches: after a FAULT, a short clean stretch (one stale period ending) does not
// reset it; only recovery_time of clean inputs does. The start-up SAFE_STATE keeps reset_time.
TEST(DoorModeLogic, SafeStateAfterAFaultLatchesForTheRecoveryTimeAndIsCounted) {
  static_assert(P{}.recovery_time > 2 * P{}.reset_time);
  SimpleDoor door = ReadyDoor();
  EXPECT_EQ(door.logic.safe_state_entries(), 0u) << "the start-up SAFE_STATE is no entry";
  EXPECT_FALSE(door.logic.fault_latched());
  for (int stall = 0; stall < 5; ++stall) {
    door.in.estimate_fresh = false;  // a deadline miss on a loaded host
    door.Step();
    EXPECT_EQ(door.mode(), Mode::kSafeState);
    door.in.estimate_fresh = true;
    // Clean for twice the start-up reset_time, still well short of recovery_time.
    door.RunFor(2 * P{}.reset_time);
    EXPECT_EQ(door.mode(), Mode::kSafeState) << "stall " << stall << ": the safe state latches";
    EXPECT_TRUE(door.logic.fault_latched());
  }
  EXPECT_EQ(door.logic.safe_state_entries(), 1u) << "one entry: it never left";
  EXPECT_EQ(door.logic.safe_state_recoveries(), 0u);
  // Clean from now on: the reset fires recovery_time after the first clean cycle (1 ms steps;
  // one step of slack for the rounding of the accumulated time).
  const double clean_from = door.in.time - 2 * P{}.reset_time;
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, P{}.recovery_time + 0.01));
  EXPECT_NEAR(door.transitions.back().time - clean_from, P{}.recovery_time, SimpleDoor::kDt * 1.5);
  EXPECT_EQ(door.transitions.back().signal, Signal::kReset);
  EXPECT_FALSE(door.logic.fault_latched());
  EXPECT_EQ(door.logic.safe_state_entries(), 1u);
  EXPECT_EQ(door.logic.safe_state_recoveries(), 1u);
}

TEST(DoorModeLogic, StopRequestResetsTheLatchedSafeStateOnceTheFaultIsGone) {
  SimpleDoor door = ReadyDoor();
  door.in.component_fault = true;
  door.Step();
  ASSERT_EQ(door.mode(), Mode::kSafeState);
  door.in.component_fault = false;
  door.Step();
  door.Request(Request::kStop);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kReady) << "the explicit reset needs no clean stretch";
  EXPECT_EQ(door.logic.safe_state_recoveries(), 1u);
}

TEST(DoorModeLogic, WithoutAutoResetOnlyTheUsersStopRequestLeavesSafeState) {
  P p;
  p.auto_reset = false;
  SimpleDoor door(p);
  door.RunFor(1.0);
  EXPECT_EQ(door.mode(), Mode::kSafeState);
  door.Request(Request::kStop);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kReady);
  EXPECT_EQ(door.transitions.back().signal, Signal::kReset);
}

TEST(DoorModeLogic, InvalidOrSilentEstimateIsAFault) {
  for (int which = 0; which < 2; ++which) {
    SimpleDoor door = ReadyDoor(0.3);
    door.Request(Request::kAutoOpen);
    door.RunFor(0.2);
    (which == 0 ? door.in.estimate_valid : door.in.estimate_fresh) = false;
    door.Step();
    EXPECT_EQ(door.mode(), Mode::kSafeState) << which;
  }
}

TEST(DoorModeLogic, FaultBeatsARequestInTheSameCycle) {
  SimpleDoor door = ReadyDoor(0.3);
  door.in.component_fault = true;
  door.Request(Request::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kSafeState);
}

// Lock: an opening from the latch asks for RELEASE and holds the door until the latch is open.
TEST(DoorModeLogic, AutoOpenFromTheLatchReleasesTheLockBeforeMoving) {
  SimpleDoor door = ReadyDoor(0.0);
  ASSERT_EQ(door.in.latch, Latch::kMainLatch);
  door.Request(Request::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoOpen);
  EXPECT_TRUE(door.out().motion_hold);
  EXPECT_EQ(door.out().lock, LockAction::kRelease);
  ASSERT_TRUE(door.out().goal);
  EXPECT_DOUBLE_EQ(*door.out().goal, 0.0) << "held where it is";
  door.RunFor(0.3);
  EXPECT_EQ(door.mode(), Mode::kAutoOpen) << "waiting is not a stall";
  EXPECT_DOUBLE_EQ(door.in.position, 0.0);
  door.in.latch = Latch::kReleasing;
  door.RunFor(0.1);
  EXPECT_TRUE(door.out().motion_hold);
  EXPECT_EQ(door.out().lock, LockAction::kRelease);
  door.in.latch = Latch::kOpen;
  door.Step();
  EXPECT_FALSE(door.out().motion_hold);
  EXPECT_EQ(door.out().lock, LockAction::kNone);
  EXPECT_DOUBLE_EQ(*door.out().goal, 1.2);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 5.0));
  EXPECT_NEAR(door.in.position, 1.2, P{}.target_tolerance);
}

TEST(DoorModeLogic, AnOpeningGivesUpWhenTheLatchDoesNotRelease) {
  SimpleDoor door = ReadyDoor(0.0);
  door.Request(Request::kAutoOpen);
  door.Step();
  door.RunFor(P{}.release_timeout - 0.01);
  EXPECT_EQ(door.mode(), Mode::kAutoOpen);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 0.02));
  EXPECT_EQ(door.out().lock, LockAction::kNone);
}

// Lock: a door that reaches PRE_LATCH while closing is cinched into MAIN_LATCH.
TEST(DoorModeLogic, AutoCloseCinchesAtPreLatchAndFinishesInTheMainLatch) {
  SimpleDoor door = ReadyDoor(0.6);
  door.latch_on_contact = Latch::kPreLatch;
  door.Request(Request::kAutoClose);
  door.Step();
  EXPECT_DOUBLE_EQ(*door.out().goal, 0.0);
  ASSERT_TRUE(door.RunUntil([&] { return door.in.latch == Latch::kPreLatch; }, 5.0));
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoClose);
  EXPECT_EQ(door.out().lock, LockAction::kCinch);
  door.in.clamping = ClampLevel::kWarning;  // never pull a trapped hand into the lock
  door.Step();
  EXPECT_NE(door.out().lock, LockAction::kCinch);
  SimpleDoor again = ReadyDoor(0.6);
  again.latch_on_contact = Latch::kPreLatch;
  again.Request(Request::kAutoClose);
  ASSERT_TRUE(again.RunUntil([&] { return again.in.latch == Latch::kPreLatch; }, 5.0));
  again.RunFor(0.05);
  EXPECT_EQ(again.out().lock, LockAction::kCinch);
  again.in.latch = Latch::kMainLatch;  // the cinch pulled it in
  ASSERT_TRUE(again.RunUntilMode(Mode::kReady, 1.0));
  EXPECT_EQ(again.out().lock, LockAction::kNone);
}

TEST(DoorModeLogic, AutoCloseIntoTheMainLatchFinishes) {
  SimpleDoor door = ReadyDoor(0.6);
  door.Request(Request::kAutoClose);
  ASSERT_TRUE(door.RunUntilMode(Mode::kReady, 5.0));
  EXPECT_EQ(door.in.latch, Latch::kMainLatch);
  door.Request(Request::kAutoClose);  // closed already
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kReady);
}

TEST(DoorModeLogic, ATouchThatComesWithARequestStillStopsTheMotion) {
  SimpleDoor door = ReadyDoor(0.4);
  door.in.touch = true;
  door.Request(Request::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoOpen);
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kRegularStop);
  EXPECT_EQ(door.transitions.back().signal, Signal::kTouch);
}

TEST(DoorModeLogic, AHandOnTheDoorInReadyIsHandMode) {
  SimpleDoor door = ReadyDoor(0.4);
  door.in.touch = true;
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kHandMode);
  door.Request(Request::kAutoClose);  // a request from hand mode starts the motion
  door.Step();
  EXPECT_EQ(door.mode(), Mode::kAutoClose);
}

}  // namespace
}  // namespace activedoor::state_machine
