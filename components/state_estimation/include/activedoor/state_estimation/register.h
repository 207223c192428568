#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::state_estimation {

// Adds door.state_estimation.
void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::state_estimation
