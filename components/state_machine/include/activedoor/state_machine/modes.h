// The discrete vocabulary of the door's state machine (thesis 5.2.3.1, Tab. 5.4 / Fig. 5.17):
// modes, the signals that move between them, the control law each mode selects and what the
// machine asks of the door lock. Plain enums with no middleware; the component maps them to
// msg::DoorModeState, msg::DoorSignal, msg::ControlLaw and msg::LockRequest. The enumerators of
// Mode, ControlLaw and LockAction are listed in the order of their IDL counterparts, which the
// component checks at compile time.
#pragma once

#include <cstdint>
#include <string_view>

namespace activedoor::state_machine {

enum class Mode : std::uint8_t {
  kReady,          // rdy: idle at standstill (FINISH received from the previous mode)
  kAutoOpen,       // ao: open to the goal (AO)
  kAutoClose,      // ac: close into the latch (AC)
  kAutoPushOpen,   // apo: open slowly while APO is held
  kAutoPushClose,  // apc: close slowly while APC is held
  kPushStop,       // ps: stop after APO/APC was released
  kRegularStop,    // rs: smooth stop (new triggering signal)
  kEmergencyStop,  // es: stop short (EMERGENCY)
  kHandMode,       // hd: manual, power-assisted operation (TOUCH)
  kSafeState,      // input lost or fault: actuator off and braked until RESET
};
inline constexpr int kModeCount = 10;

enum class Signal : std::uint8_t {
  kAO,         // auto open requested
  kAC,         // auto close requested
  kAPO,        // auto push open pressed
  kAPC,        // auto push close pressed
  kRelease,    // APO/APC released
  kStop,       // the user's STOP request; a "new triggering signal" that is not in Tab. 5.4
  kTouch,      // the touch sensor came on (rising edge)
  kEmergency,  // emergency stop: the user's request, clamping or an imminent collision
  kFinish,     // the current motion or stop is complete
  kFault,      // component fault, invalid or silent estimate
  kReset,      // leave SAFE_STATE (user STOP request there, or automatic once inputs are clean)
};
inline constexpr int kSignalCount = 11;

enum class ControlLaw : std::uint8_t { kNone, kMotionControl, kImpedanceControl, kEmergencyBrake };

enum class LockAction : std::uint8_t { kNone, kRelease, kCinch };

// Position of the latch as the door lock reports it (SensorFrame::latch_state).
enum class Latch : std::uint8_t { kUnknown, kOpen, kPreLatch, kMainLatch, kReleasing, kFault };

// Why an EMERGENCY signal was raised; the transition table's guards tell them apart.
enum class EmergencyCause : std::uint8_t {
  kNone,
  kUser,
  kClamping,      // clamping WARNING while closing
  kClampingStop,  // clamping STOP while closing: the body part is about to be caught
  kObstacle,
};

std::string_view ToString(Mode mode);
std::string_view ToString(Signal signal);
std::string_view ToString(ControlLaw law);
std::string_view ToString(LockAction action);

// The law of the contract's mode table: impedance control at rest and in hand mode, motion
// control for automatic motions and their smooth stops, the emergency brake, and nothing in
// SAFE_STATE (the hal blocks: zero torque and brake).
constexpr ControlLaw LawFor(Mode mode) {
  switch (mode) {
    case Mode::kReady:
    case Mode::kHandMode:
      return ControlLaw::kImpedanceControl;
    case Mode::kAutoOpen:
    case Mode::kAutoClose:
    case Mode::kAutoPushOpen:
    case Mode::kAutoPushClose:
    case Mode::kPushStop:
    case Mode::kRegularStop:
      return ControlLaw::kMotionControl;
    case Mode::kEmergencyStop:
      return ControlLaw::kEmergencyBrake;
    case Mode::kSafeState:
      return ControlLaw::kNone;
  }
  return ControlLaw::kNone;
}

// Modes in which motion control drives the door toward a goal.
constexpr bool IsAutomaticMotion(Mode mode) {
  return mode == Mode::kAutoOpen || mode == Mode::kAutoClose || mode == Mode::kAutoPushOpen ||
         mode == Mode::kAutoPushClose;
}
constexpr bool IsClosingMotion(Mode mode) {
  return mode == Mode::kAutoClose || mode == Mode::kAutoPushClose;
}
constexpr bool IsOpeningMotion(Mode mode) {
  return mode == Mode::kAutoOpen || mode == Mode::kAutoPushOpen;
}
constexpr bool IsStop(Mode mode) {
  return mode == Mode::kPushStop || mode == Mode::kRegularStop || mode == Mode::kEmergencyStop;
}
// The latch holds the door (closed, or caught in the first stage).
constexpr bool IsLatched(Latch latch) {
  return latch == Latch::kMainLatch || latch == Latch::kPreLatch;
}

}  // namespace activedoor::state_machine
