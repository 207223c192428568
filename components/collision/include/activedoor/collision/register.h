#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::collision {

void RegisterComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::collision
