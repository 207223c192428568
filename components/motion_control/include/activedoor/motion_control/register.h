#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::motion_control {

// Adds door.motion_control.
void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::motion_control
