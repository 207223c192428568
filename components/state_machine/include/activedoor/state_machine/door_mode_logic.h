// DoorModeLogic: one control cycle of the door's discrete state control (thesis 5.2.3.1).
// Derives the signals from the inputs (SignalDeriver), fires at most one row of the transition
// table (DoorStateMachine; the highest-priority signal that has a row wins, the others of that
// cycle are dropped, except a TOUCH, which is raised again next cycle) and computes what the mode
// asks of the rest of the door:
//
//   law          LawFor(mode): impedance in READY and HAND_MODE, motion control in the automatic
//                modes and their smooth stops, emergency brake in EMERGENCY_STOP, none in
//                SAFE_STATE.
//   goal         AUTO_OPEN: min(requested target, or max_opening, max_opening), never below the
//                position the motion starts from (an opening never closes the door);
//                after a clamping stop (Regular or Emergency Stop with the reversal armed):
//                min(rest position + reverse_distance, max_opening).
//                AUTO_PUSH_OPEN: max_opening. AUTO_CLOSE, AUTO_PUSH_CLOSE: 0 (the latch).
//                No goal in the other modes. Bounding by phi_obs is motion control's job.
//   motion_hold  an opening that starts with the door in the latch (PRE_LATCH, MAIN_LATCH or
//                RELEASING) waits for the latch to open; meanwhile the published goal is the
//                position where it waits, so motion control holds the door there.
//   safe state   the start-up SAFE_STATE resets after reset_time of clean inputs; a SAFE_STATE
//                that a FAULT entered latches: it resets after recovery_time of clean inputs
//                (or the user's STOP request once the fault is gone). Entries by a FAULT and the
//                RESETs out of them are counted.
//   lock         RELEASE while an opening waits for the latch; CINCH while the door sits in
//                PRE_LATCH in READY, HAND_MODE, AUTO_CLOSE or AUTO_PUSH_CLOSE with no clamping
//                warning (never pull a trapped body part into the lock); otherwise NONE.
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/state_machine/cycle_inputs.h"
#include "activedoor/state_machine/door_state_machine.h"
#include "activedoor/state_machine/mode_parameters.h"
#include "activedoor/state_machine/signal_deriver.h"

namespace activedoor::state_machine {

struct ModeOutputs {
  Mode mode = Mode::kSafeState;
  ControlLaw law = ControlLaw::kNone;
  std::optional<double> goal;  // [rad] goal for motion control (the hold position while held)
  LockAction lock = LockAction::kNone;
  bool motion_hold = false;  // the opening waits for the latch

  bool operator==(const ModeOutputs&) const = default;
};

struct TransitionRecord {
  Mode from = Mode::kSafeState;
  Mode to = Mode::kSafeState;
  Signal signal = Signal::kFault;
  double time = 0.0;                // [s]
  const Transition* row = nullptr;  // the row of kTransitionTable that fired
};

struct CycleResult {
  ModeOutputs outputs;
  std::optional<TransitionRecord> transition;  // set when the mode changed this cycle
  DerivedSignals signals;
};

class DoorModeLogic {
 public:
  explicit DoorModeLogic(ModeParameters parameters = {}, Mode initial = Mode::kSafeState);

  CycleResult Step(const CycleInputs& in);

  Mode mode() const { return machine_.mode(); }
  const ModeOutputs& outputs() const { return outputs_; }
  const ModeParameters& parameters() const { return parameters_; }
  // SAFE_STATE was entered by a FAULT and is not left yet (the latched safe state).
  bool fault_latched() const { return view_.fault_latched; }
  // FAULT transitions into SAFE_STATE, and RESETs out of such a SAFE_STATE, since construction.
  std::uint32_t safe_state_entries() const { return safe_state_entries_; }
  std::uint32_t safe_state_recoveries() const { return safe_state_recoveries_; }

 private:
  void Enter(const Transition& row, const CycleInputs& in, const DerivedSignals& signals);
  void UpdateHold(const CycleInputs& in);
  ModeOutputs ComputeOutputs(const CycleInputs& in) const;

  ModeParameters parameters_;
  DoorStateMachine machine_;
  SignalDeriver deriver_;
  ModeView view_;
  bool reverse_armed_ = false;
  double hold_position_ = 0.0;  // [rad]
  std::uint32_t safe_state_entries_ = 0;
  std::uint32_t safe_state_recoveries_ = 0;
  ModeOutputs outputs_;
};

}  // namespace activedoor::state_machine
