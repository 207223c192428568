#include "activedoor/state_machine/signal_deriver.h"

#include <algorithm>
#include <cmath>

namespace activedoor::state_machine {

bool DerivedSignals::Contains(Signal s) const {
  return std::find(signals.begin(), signals.begin() + static_cast<std::ptrdiff_t>(count), s) !=
         signals.begin() + static_cast<std::ptrdiff_t>(count);
}

std::optional<Signal> SignalDeriver::UserSignal(const UserEvent& event, Mode mode) const {
  switch (event.request) {
    case Request::kAutoOpen:
      return Signal::kAO;
    case Request::kAutoClose:
      return Signal::kAC;
    case Request::kPushOpen:
      if (event.active) return Signal::kAPO;
      if (mode == Mode::kAutoPushOpen) return Signal::kRelease;
      return std::nullopt;
    case Request::kPushClose:
      if (event.active) return Signal::kAPC;
      if (mode == Mode::kAutoPushClose) return Signal::kRelease;
      return std::nullopt;
    case Request::kStop:
      return mode == Mode::kSafeState ? Signal::kReset : Signal::kStop;
    case Request::kEmergencyStop:
      return Signal::kEmergency;
    case Request::kNone:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<EmergencyCause> SignalDeriver::Emergency(const CycleInputs& in, Mode mode) const {
  if (in.user_event && in.user_event->request == Request::kEmergencyStop) {
    return EmergencyCause::kUser;
  }
  const bool stop_level =
      in.clamping == ClampLevel::kStop ||
      (in.clamping == ClampLevel::kWarning && parameters_.clamping_warning_stops_short);
  if (in.clamping != ClampLevel::kNone && IsClosingMotion(mode)) {
    return stop_level ? EmergencyCause::kClampingStop : EmergencyCause::kClamping;
  }
  const bool still_closing = in.velocity <= -parameters_.standstill_speed;
  if (stop_level && still_closing && (mode == Mode::kRegularStop || mode == Mode::kPushStop)) {
    return EmergencyCause::kClampingStop;
  }
  if ((in.danger == Danger::kStop || in.danger == Danger::kCollision) && IsAutomaticMotion(mode)) {
    return EmergencyCause::kObstacle;
  }
  return std::nullopt;
}

bool SignalDeriver::Finished(const CycleInputs& in, const ModeView& view, double rest_time) const {
  const ModeParameters& p = parameters_;
  if (IsStop(view.mode)) return rest_time >= p.standstill_dwell;
  if (IsAutomaticMotion(view.mode)) {
    if (view.motion_held) return in.time - view.held_since >= p.release_timeout;
    const bool in_latch = IsClosingMotion(view.mode) && in.latch == Latch::kMainLatch;
    const bool at_goal = view.goal && std::abs(in.position - *view.goal) <= p.target_tolerance;
    if ((in_latch || at_goal) && rest_time >= p.standstill_dwell) return true;
    return rest_time >= p.stall_time;
  }
  if (view.mode == Mode::kHandMode) return !in.touch && rest_time >= p.hand_dwell;
  return false;
}

DerivedSignals SignalDeriver::Derive(const CycleInputs& in, const ModeView& view) {
  DerivedSignals out;

  out.fault_present = in.component_fault || !in.estimate_valid || !in.estimate_fresh;
  if (out.fault_present) {
    clean_since_.reset();
    out.Add(Signal::kFault);
  } else if (!clean_since_) {
    clean_since_ = in.time;
  }

  if (const auto cause = Emergency(in, view.mode)) {
    out.emergency_cause = *cause;
    out.Add(Signal::kEmergency);
  }

  if (in.user_event) {
    const auto signal = UserSignal(*in.user_event, view.mode);
    if (signal && *signal != Signal::kEmergency) out.Add(*signal);
    if (signal == Signal::kAO) out.requested_target = in.user_event->target;
  }

  const double hold = view.fault_latched ? parameters_.recovery_time : parameters_.reset_time;
  if (view.mode == Mode::kSafeState && parameters_.auto_reset && clean_since_ &&
      in.time - *clean_since_ >= hold && !out.Contains(Signal::kReset)) {
    out.Add(Signal::kReset);
  }

  if (in.touch && !touch_before_) out.Add(Signal::kTouch);
  touch_before_ = in.touch;

  // A standstill is only believed from a valid estimate.
  const bool at_rest = in.estimate_valid && std::abs(in.velocity) < parameters_.standstill_speed;
  if (!at_rest) {
    rest_since_.reset();
  } else if (!rest_since_) {
    rest_since_ = in.time;
  }
  const double rest_time = rest_since_ ? in.time - std::max(*rest_since_, view.motion_since) : -1.0;
  if (Finished(in, view, rest_time)) out.Add(Signal::kFinish);
  return out;
}

}  // namespace activedoor::state_machine
