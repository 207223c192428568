#include "activedoor/state_machine/door_state_machine.h"

namespace activedoor::state_machine {

const Transition* DoorStateMachine::Find(Mode from, Signal signal, const GuardContext& context) {
  for (const Transition& row : kTransitionTable) {
    if (row.from == from && row.signal == signal && GuardHolds(row.guard, context)) return &row;
  }
  return nullptr;
}

const Transition* DoorStateMachine::Fire(Signal signal, const GuardContext& context) {
  const Transition* row = Find(mode_, signal, context);
  if (row != nullptr) mode_ = row->to;
  return row;
}

}  // namespace activedoor::state_machine
