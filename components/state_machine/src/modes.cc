#include "activedoor/state_machine/modes.h"

namespace activedoor::state_machine {

std::string_view ToString(Mode mode) {
  switch (mode) {
    case Mode::kReady:
      return "READY";
    case Mode::kAutoOpen:
      return "AUTO_OPEN";
    case Mode::kAutoClose:
      return "AUTO_CLOSE";
    case Mode::kAutoPushOpen:
      return "AUTO_PUSH_OPEN";
    case Mode::kAutoPushClose:
      return "AUTO_PUSH_CLOSE";
    case Mode::kPushStop:
      return "PUSH_STOP";
    case Mode::kRegularStop:
      return "REGULAR_STOP";
    case Mode::kEmergencyStop:
      return "EMERGENCY_STOP";
    case Mode::kHandMode:
      return "HAND_MODE";
    case Mode::kSafeState:
      return "SAFE_STATE";
  }
  return "?";
}

std::string_view ToString(Signal signal) {
  switch (signal) {
    case Signal::kAO:
      return "AO";
    case Signal::kAC:
      return "AC";
    case Signal::kAPO:
      return "APO";
    case Signal::kAPC:
      return "APC";
    case Signal::kRelease:
      return "RELEASE";
    case Signal::kStop:
      return "STOP";
    case Signal::kTouch:
      return "TOUCH";
    case Signal::kEmergency:
      return "EMERGENCY";
    case Signal::kFinish:
      return "FINISH";
    case Signal::kFault:
      return "FAULT";
    case Signal::kReset:
      return "RESET";
  }
  return "?";
}

std::string_view ToString(ControlLaw law) {
  switch (law) {
    case ControlLaw::kNone:
      return "NONE";
    case ControlLaw::kMotionControl:
      return "MOTION_CONTROL";
    case ControlLaw::kImpedanceControl:
      return "IMPEDANCE_CONTROL";
    case ControlLaw::kEmergencyBrake:
      return "EMERGENCY_BRAKE";
  }
  return "?";
}

std::string_view ToString(LockAction action) {
  switch (action) {
    case LockAction::kNone:
      return "NONE";
    case LockAction::kRelease:
      return "RELEASE";
    case LockAction::kCinch:
      return "CINCH";
  }
  return "?";
}

}  // namespace activedoor::state_machine
