#include "activedoor/sim/runner/register.h"

#include "activedoor/sim/runner/scenario_world.h"

namespace activedoor::sim {

void RegisterScenarioComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<ScenarioWorld>(
      "sim.scenario",
      "a scenario's world: simulated door ECUs on CAN, user, buttons, obstacles, faults; "
      "records the run and checks its expectations"));
}

}  // namespace activedoor::sim
