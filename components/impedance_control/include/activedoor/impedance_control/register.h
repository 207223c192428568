#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::impedance_control {

// Adds door.impedance_control.
void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::impedance_control
