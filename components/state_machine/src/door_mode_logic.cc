#include "activedoor/state_machine/door_mode_logic.h"

#include <algorithm>

namespace activedoor::state_machine {

namespace {
bool LatchHoldsDoor(Latch latch) { return IsLatched(latch) || latch == Latch::kReleasing; }
}  // namespace

DoorModeLogic::DoorModeLogic(ModeParameters parameters, Mode initial)
    : parameters_(parameters), machine_(initial), deriver_(parameters_) {
  view_.mode = initial;
  outputs_.mode = initial;
  outputs_.law = LawFor(initial);
}

void DoorModeLogic::UpdateHold(const CycleInputs& in) {
  if (view_.motion_held && !LatchHoldsDoor(in.latch)) {
    view_.motion_held = false;
    view_.motion_since = in.time;
  }
}

void DoorModeLogic::Enter(const Transition& row, const CycleInputs& in,
                          const DerivedSignals& signals) {
  const ModeParameters& p = parameters_;
  if (row.to == Mode::kSafeState) {
    ++safe_state_entries_;
  } else if (view_.fault_latched) {
    ++safe_state_recoveries_;
  }
  view_.fault_latched = row.to == Mode::kSafeState;
  view_.mode = row.to;
  view_.motion_since = in.time;
  view_.motion_held = false;
  view_.goal.reset();
  reverse_armed_ = row.effect == Effect::kArmReverse;
  switch (row.to) {
    case Mode::kAutoOpen: {
      const double wanted = row.effect == Effect::kReverse
                                ? in.position + p.reverse_distance
                                : signals.requested_target.value_or(p.max_opening);
      view_.goal = std::max(std::min(wanted, p.max_opening), std::max(in.position, 0.0));
      break;
    }
    case Mode::kAutoPushOpen:
      view_.goal = p.max_opening;
      break;
    case Mode::kAutoClose:
    case Mode::kAutoPushClose:
      view_.goal = 0.0;
      break;
    default:
      break;
  }
  if (IsOpeningMotion(row.to) && LatchHoldsDoor(in.latch)) {
    view_.motion_held = true;
    view_.held_since = in.time;
    hold_position_ = in.position;
  }
}

ModeOutputs DoorModeLogic::ComputeOutputs(const CycleInputs& in) const {
  ModeOutputs out;
  out.mode = machine_.mode();
  out.law = LawFor(out.mode);
  out.motion_hold = view_.motion_held;
  out.goal = view_.motion_held ? std::optional<double>(hold_position_) : view_.goal;
  const bool cinch_mode =
      out.mode == Mode::kReady || out.mode == Mode::kHandMode || IsClosingMotion(out.mode);
  if (view_.motion_held) {
    out.lock = LockAction::kRelease;
  } else if (in.latch == Latch::kPreLatch && cinch_mode && in.clamping == ClampLevel::kNone) {
    out.lock = LockAction::kCinch;
  }
  return out;
}

CycleResult DoorModeLogic::Step(const CycleInputs& in) {
  CycleResult result;
  UpdateHold(in);
  result.signals = deriver_.Derive(in, view_);
  GuardContext context;
  context.touch = in.touch;
  context.latched = IsLatched(in.latch);
  context.fault_present = result.signals.fault_present;
  context.emergency_cause = result.signals.emergency_cause;
  context.reverse_armed = reverse_armed_;
  for (std::size_t i = 0; i < result.signals.count; ++i) {
    const Signal signal = result.signals.signals[i];
    const Mode from = machine_.mode();
    if (const Transition* row = machine_.Fire(signal, context)) {
      Enter(*row, in, result.signals);
      result.transition = TransitionRecord{from, row->to, signal, in.time, row};
      if (signal != Signal::kTouch && result.signals.Contains(Signal::kTouch)) {
        deriver_.RepeatTouch();
      }
      break;
    }
  }
  outputs_ = ComputeOutputs(in);
  result.outputs = outputs_;
  return result;
}

}  // namespace activedoor::state_machine
