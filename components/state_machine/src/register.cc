#include "activedoor/state_machine/register.h"

#include "activedoor/state_machine/door_state_machine_component.h"

namespace activedoor::state_machine {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<DoorStateMachineComponent>(
      "door.state_machine",
      "door mode of Tab. 5.4 (+ SAFE_STATE) from requests, touch, clamping, collision and faults; "
      "selects the control law, the motion goal and the lock request"));
}

}  // namespace activedoor::state_machine
