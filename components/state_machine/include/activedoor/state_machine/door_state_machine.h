// DoorStateMachine: the mode of the door and nothing else. Pure: the next mode depends only on
// the current mode, the signal and the guard context, as kTransitionTable lists it.
#pragma once

#include "activedoor/state_machine/transition_table.h"

namespace activedoor::state_machine {

class DoorStateMachine {
 public:
  // The door starts in SAFE_STATE: nothing is known until the inputs are clean and RESET comes.
  explicit DoorStateMachine(Mode initial = Mode::kSafeState) : mode_(initial) {}

  Mode mode() const { return mode_; }

  // The row that `signal` fires in `from` under `context`, or nullptr when there is none.
  static const Transition* Find(Mode from, Signal signal, const GuardContext& context);

  // Applies the row `signal` fires in the current mode; returns it, or nullptr (mode unchanged).
  const Transition* Fire(Signal signal, const GuardContext& context);

 private:
  Mode mode_;
};

}  // namespace activedoor::state_machine
