#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::obstacle_detection {

// Adds perception.obstacle_detection.
void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::obstacle_detection
