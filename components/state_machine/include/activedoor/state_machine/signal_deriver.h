// SignalDeriver: turns one cycle's inputs into the signals of Tab. 5.4, in priority order.
// Pure apart from its own memory (edges and dwell timers); time comes in with the inputs.
//
//   FAULT      every cycle while a watched component reports a fault or the estimate is invalid
//              or silent (level: SAFE_STATE has no FAULT row, so it simply stays).
//   EMERGENCY  the user's EMERGENCY_STOP request (any mode); a clamping WARNING (kClamping) or
//              STOP (kClampingStop) during AUTO_CLOSE / AUTO_PUSH_CLOSE; a clamping STOP during
//              REGULAR_STOP / PUSH_STOP while the door still closes (kClampingStop); with
//              clamping_warning_stops_short a WARNING counts as a STOP; collision
//              DANGER_STOP or
//              COLLISION during an automatic motion (cause kObstacle). A user emergency beats
//              clamping, clamping beats an obstacle (reversing frees a trapped body part).
//   AO AC      on the AUTO_OPEN / AUTO_CLOSE request.
//   APO APC    on a push request with active = true; RELEASE on the same push request with
//              active = false while its push mode runs.
//   STOP       on the STOP request; in SAFE_STATE the STOP request is the RESET instead.
//   RESET      also by itself in SAFE_STATE, when auto_reset is on and no fault was present for
//              reset_time (the start-up SAFE_STATE) or recovery_time (a SAFE_STATE a FAULT
//              entered: it latches; the end of one stale period is never enough).
//   TOUCH      on the rising edge of the touch sensor (a hand that stays on the door does not
//              stop the reversal after clamping; FINISH's guard reads the level).
//   FINISH     stop modes: at rest for standstill_dwell. Automatic motions: goal reached
//              (|position - goal| <= target_tolerance, or MAIN_LATCH while closing) and at rest
//              for standstill_dwell, or at rest for stall_time short of the goal; while the
//              motion waits for the latch, after release_timeout. Hand mode: not touched and at
//              rest for hand_dwell. "At rest" counts from the later of the standstill's start and
//              the start of the motion (mode entry, or the latch's release).
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "activedoor/state_machine/cycle_inputs.h"
#include "activedoor/state_machine/mode_parameters.h"

namespace activedoor::state_machine {

struct DerivedSignals {
  static constexpr std::size_t kMax = 6;
  std::array<Signal, kMax> signals{};  // highest priority first
  std::size_t count = 0;
  EmergencyCause emergency_cause = EmergencyCause::kNone;
  bool fault_present = false;
  std::optional<double> requested_target;  // of this cycle's AO request

  void Add(Signal s) {
    if (count < kMax) signals[count++] = s;
  }
  bool Contains(Signal s) const;
};

// What the deriver needs to know about the mode the machine is in.
struct ModeView {
  Mode mode = Mode::kSafeState;
  double motion_since = 0.0;   // [s] mode entry, or when the latch let the motion go
  std::optional<double> goal;  // [rad] of an automatic motion
  bool motion_held = false;    // opening waits for the latch to release
  double held_since = 0.0;     // [s]
  bool fault_latched = false;  // SAFE_STATE was entered by a FAULT (not the start-up one)
};

class SignalDeriver {
 public:
  explicit SignalDeriver(const ModeParameters& parameters) : parameters_(parameters) {}

  DerivedSignals Derive(const CycleInputs& in, const ModeView& view);

  // The TOUCH of this cycle lost to a signal of higher priority: raise it again next cycle if
  // the hand is still there, so a touch that comes with a request still stops the motion.
  void RepeatTouch() { touch_before_ = false; }

 private:
  std::optional<Signal> UserSignal(const UserEvent& event, Mode mode) const;
  std::optional<EmergencyCause> Emergency(const CycleInputs& in, Mode mode) const;
  bool Finished(const CycleInputs& in, const ModeView& view, double rest_time) const;

  ModeParameters parameters_;
  bool touch_before_ = false;
  std::optional<double> rest_since_;   // [s] start of the current standstill
  std::optional<double> clean_since_;  // [s] start of the current fault-free stretch
};

}  // namespace activedoor::state_machine
