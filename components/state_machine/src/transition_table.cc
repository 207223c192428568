#include "activedoor/state_machine/transition_table.h"

namespace activedoor::state_machine {

bool GuardHolds(Guard guard, const GuardContext& context) {
  switch (guard) {
    case Guard::kNone:
      return true;
    case Guard::kTouchOn:
      return context.touch;
    case Guard::kNotLatched:
      return !context.latched;
    case Guard::kFaultCleared:
      return !context.fault_present;
    case Guard::kClamping:
      return context.emergency_cause == EmergencyCause::kClamping ||
             context.emergency_cause == EmergencyCause::kClampingStop;
    case Guard::kClampingStop:
      return context.emergency_cause == EmergencyCause::kClampingStop;
    case Guard::kObstacle:
      return context.emergency_cause == EmergencyCause::kObstacle;
    case Guard::kReverseArmed:
      return context.reverse_armed;
  }
  return false;
}

std::string_view ToString(Guard guard) {
  switch (guard) {
    case Guard::kNone:
      return "";
    case Guard::kTouchOn:
      return "touch on";
    case Guard::kNotLatched:
      return "not latched";
    case Guard::kFaultCleared:
      return "fault cleared";
    case Guard::kClamping:
      return "clamping";
    case Guard::kClampingStop:
      return "clamping stop";
    case Guard::kObstacle:
      return "obstacle";
    case Guard::kReverseArmed:
      return "reverse armed";
  }
  return "?";
}

}  // namespace activedoor::state_machine
