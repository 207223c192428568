// The transition table of the door's state machine, one row per transition, to be read against
// Tab. 5.4 / Fig. 5.17 (thesis 5.2.3.1) plus SAFE_STATE.
//
// A row fires when the machine is in `from`, `signal` arrives and `guard` holds; rows are tried
// in the order listed and the first match wins, so a guarded row comes before the unguarded row
// of the same (from, signal). A (mode, signal) pair with no row leaves the mode unchanged.
//
// Decisions where Tab. 5.4 is silent (a door engineer's choices):
//  * Any new triggering signal during an automatic motion (AO, AC, APO, APC, STOP, TOUCH; a second
//    press of the running motion's own button too) is a Regular Stop, not a retarget.
//  * A stop always completes: requests that arrive during PUSH_STOP, REGULAR_STOP or
//    EMERGENCY_STOP are dropped; the user presses again once the door is at rest.
//  * Clamping while closing is an EMERGENCY whose answer is "stop and reverse": a clamping
//    WARNING is a Regular Stop that arms the reversal, and its FINISH opens the door by the
//    reversing distance. A clamping STOP (the body part is about to be caught) stops short
//    instead: EMERGENCY_STOP, also out of a Regular Stop that has not brought the door to rest
//    yet (a smooth stop within the automatic deceleration limit may be too long for the gap),
//    and it keeps the reversal armed. A user's emergency stop cancels the reversal.
//  * An imminent collision while opening is a Regular Stop (motion control bounds the opening
//    by phi_obs anyway); while closing it is an Emergency Stop.
//  * EMERGENCY in READY does nothing (the door is at rest and held); in HAND_MODE the user's
//    emergency stop brakes a hand-guided door too.
//  * AC and APC do nothing on a latched door (it is closed already).
//  * SAFE_STATE is left only by RESET, and only once the fault is gone.
#pragma once

#include <span>
#include <string_view>

#include "activedoor/state_machine/modes.h"

namespace activedoor::state_machine {

// What a guard may look at, as of this cycle.
struct GuardContext {
  bool touch = false;          // touch sensor on
  bool latched = false;        // latch in PRE_LATCH or MAIN_LATCH
  bool fault_present = false;  // a component fault, or the estimate invalid or silent
  EmergencyCause emergency_cause = EmergencyCause::kNone;  // of this cycle's EMERGENCY
  bool reverse_armed = false;  // the current stop was started by clamping while closing
};

enum class Guard : std::uint8_t {
  kNone,          // always
  kTouchOn,       // the user still touches the door
  kNotLatched,    // the door is not in the latch
  kFaultCleared,  // no fault present any more
  kClamping,      // the EMERGENCY comes from clamping (WARNING or STOP)
  kClampingStop,  // the EMERGENCY comes from a clamping STOP
  kObstacle,      // the EMERGENCY comes from the collision monitor
  kReverseArmed,  // this stop was caused by clamping while closing
};

// What the transition does besides changing the mode.
enum class Effect : std::uint8_t {
  kNone,
  kArmReverse,  // remember to reverse once the stop is complete
  kReverse,     // the automatic opening is the reversal: goal = rest position + distance
};

struct Transition {
  Mode from;
  Signal signal;
  Guard guard;
  Mode to;
  Effect effect;
  std::string_view why;
};

bool GuardHolds(Guard guard, const GuardContext& context);
std::string_view ToString(Guard guard);

namespace table {
using M = Mode;
using S = Signal;
using G = Guard;
using E = Effect;

// clang-format off
inline constexpr Transition kRows[] = {
  // from               signal         guard              to                  effect
  {M::kReady,          S::kAO,        G::kNone,          M::kAutoOpen,       E::kNone,       "open to the goal"},
  {M::kReady,          S::kAC,        G::kNotLatched,    M::kAutoClose,      E::kNone,       "close into the latch"},
  {M::kReady,          S::kAPO,       G::kNone,          M::kAutoPushOpen,   E::kNone,       "open slowly while held"},
  {M::kReady,          S::kAPC,       G::kNotLatched,    M::kAutoPushClose,  E::kNone,       "close slowly while held"},
  {M::kReady,          S::kTouch,     G::kNone,          M::kHandMode,       E::kNone,       "a hand on the door: power-assisted manual operation"},
  {M::kReady,          S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kAutoOpen,       S::kAO,        G::kNone,          M::kRegularStop,    E::kNone,       "pressed again: stop"},
  {M::kAutoOpen,       S::kAC,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoOpen,       S::kAPO,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoOpen,       S::kAPC,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoOpen,       S::kStop,      G::kNone,          M::kRegularStop,    E::kNone,       "stop requested"},
  {M::kAutoOpen,       S::kTouch,     G::kNone,          M::kRegularStop,    E::kNone,       "touched during the motion: stop"},
  {M::kAutoOpen,       S::kEmergency, G::kObstacle,      M::kRegularStop,    E::kNone,       "obstacle ahead: smooth stop, phi_obs bounds the goal anyway"},
  {M::kAutoOpen,       S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency: stop short"},
  {M::kAutoOpen,       S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "goal reached, door at rest"},
  {M::kAutoOpen,       S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kAutoClose,      S::kAO,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoClose,      S::kAC,        G::kNone,          M::kRegularStop,    E::kNone,       "pressed again: stop"},
  {M::kAutoClose,      S::kAPO,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoClose,      S::kAPC,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoClose,      S::kStop,      G::kNone,          M::kRegularStop,    E::kNone,       "stop requested"},
  {M::kAutoClose,      S::kTouch,     G::kNone,          M::kRegularStop,    E::kNone,       "touched during the motion: stop"},
  {M::kAutoClose,      S::kEmergency, G::kClampingStop,  M::kEmergencyStop,  E::kArmReverse, "about to clamp: stop short and reverse"},
  {M::kAutoClose,      S::kEmergency, G::kClamping,      M::kRegularStop,    E::kArmReverse, "clamping while closing: stop and reverse"},
  {M::kAutoClose,      S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency or collision while closing: stop short"},
  {M::kAutoClose,      S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "in the latch, door at rest"},
  {M::kAutoClose,      S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kAutoPushOpen,   S::kRelease,   G::kNone,          M::kPushStop,       E::kNone,       "button released: stop"},
  {M::kAutoPushOpen,   S::kAO,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushOpen,   S::kAC,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushOpen,   S::kAPC,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushOpen,   S::kStop,      G::kNone,          M::kRegularStop,    E::kNone,       "stop requested"},
  {M::kAutoPushOpen,   S::kTouch,     G::kNone,          M::kRegularStop,    E::kNone,       "touched during the motion: stop"},
  {M::kAutoPushOpen,   S::kEmergency, G::kObstacle,      M::kRegularStop,    E::kNone,       "obstacle ahead: smooth stop, phi_obs bounds the goal anyway"},
  {M::kAutoPushOpen,   S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency: stop short"},
  {M::kAutoPushOpen,   S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "fully open while still held"},
  {M::kAutoPushOpen,   S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kAutoPushClose,  S::kRelease,   G::kNone,          M::kPushStop,       E::kNone,       "button released: stop"},
  {M::kAutoPushClose,  S::kAO,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushClose,  S::kAC,        G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushClose,  S::kAPO,       G::kNone,          M::kRegularStop,    E::kNone,       "new triggering signal: stop"},
  {M::kAutoPushClose,  S::kStop,      G::kNone,          M::kRegularStop,    E::kNone,       "stop requested"},
  {M::kAutoPushClose,  S::kTouch,     G::kNone,          M::kRegularStop,    E::kNone,       "touched during the motion: stop"},
  {M::kAutoPushClose,  S::kEmergency, G::kClampingStop,  M::kEmergencyStop,  E::kArmReverse, "about to clamp: stop short and reverse"},
  {M::kAutoPushClose,  S::kEmergency, G::kClamping,      M::kRegularStop,    E::kArmReverse, "clamping while closing: stop and reverse"},
  {M::kAutoPushClose,  S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency or collision while closing: stop short"},
  {M::kAutoPushClose,  S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "in the latch while still held"},
  {M::kAutoPushClose,  S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kPushStop,       S::kFinish,    G::kTouchOn,       M::kHandMode,       E::kNone,       "at rest and still touched: manual operation"},
  {M::kPushStop,       S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "at rest"},
  {M::kPushStop,       S::kEmergency, G::kClampingStop,  M::kEmergencyStop,  E::kArmReverse, "about to clamp while still closing: stop short and reverse"},
  {M::kPushStop,       S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency: stop short"},
  {M::kPushStop,       S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kRegularStop,    S::kFinish,    G::kReverseArmed,  M::kAutoOpen,       E::kReverse,    "stopped after clamping: reverse by the reversing distance"},
  {M::kRegularStop,    S::kFinish,    G::kTouchOn,       M::kHandMode,       E::kNone,       "at rest and still touched: manual operation"},
  {M::kRegularStop,    S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "at rest"},
  {M::kRegularStop,    S::kEmergency, G::kClampingStop,  M::kEmergencyStop,  E::kArmReverse, "about to clamp while still closing: stop short and reverse"},
  {M::kRegularStop,    S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "emergency: stop short"},
  {M::kRegularStop,    S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kEmergencyStop,  S::kFinish,    G::kReverseArmed,  M::kAutoOpen,       E::kReverse,    "stopped short of a clamp: reverse by the reversing distance"},
  {M::kEmergencyStop,  S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "at rest"},
  {M::kEmergencyStop,  S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kHandMode,       S::kAO,        G::kNone,          M::kAutoOpen,       E::kNone,       "open to the goal"},
  {M::kHandMode,       S::kAC,        G::kNotLatched,    M::kAutoClose,      E::kNone,       "close into the latch"},
  {M::kHandMode,       S::kAPO,       G::kNone,          M::kAutoPushOpen,   E::kNone,       "open slowly while held"},
  {M::kHandMode,       S::kAPC,       G::kNotLatched,    M::kAutoPushClose,  E::kNone,       "close slowly while held"},
  {M::kHandMode,       S::kEmergency, G::kNone,          M::kEmergencyStop,  E::kNone,       "the user's emergency stop brakes a hand-guided door too"},
  {M::kHandMode,       S::kFinish,    G::kNone,          M::kReady,          E::kNone,       "let go and at rest for the hand dwell time"},
  {M::kHandMode,       S::kFault,     G::kNone,          M::kSafeState,      E::kNone,       "fault: actuator off and braked"},

  {M::kSafeState,      S::kReset,     G::kFaultCleared,  M::kReady,          E::kNone,       "fault gone and reset: back to rest"},
};
// clang-format on
}  // namespace table

inline constexpr std::span<const Transition> kTransitionTable{table::kRows};

}  // namespace activedoor::state_machine
