// The scenario world component, "sim.scenario".
#pragma once

#include "activedoor/runtime/registry.h"

namespace activedoor::sim {

void RegisterScenarioComponents(runtime::ComponentRegistry& registry);

}  // namespace activedoor::sim
