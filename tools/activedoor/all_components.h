// Every component type of the product in one registry (the CLI, the scenario tests).
#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::tools {

void RegisterAllComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::tools
