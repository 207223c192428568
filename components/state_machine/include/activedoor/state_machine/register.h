#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::state_machine {

// Adds door.state_machine.
void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::state_machine
