#include "all_components.h"

#include "activedoor/collision/register.h"
#include "activedoor/demo/register.h"
#include "activedoor/hal/register.h"
#include "activedoor/impedance_control/register.h"
#include "activedoor/motion_control/register.h"
#include "activedoor/obstacle_detection/register.h"
#include "activedoor/sim/ecus/register.h"
#include "activedoor/sim/runner/register.h"
#include "activedoor/state_estimation/register.h"
#include "activedoor/state_machine/register.h"

namespace activedoor::tools {

void RegisterAllComponents(runtime::ComponentRegistry& registry) {
  demo::RegisterComponents(registry);
  hal::RegisterComponents(registry);
  sim::ecus::RegisterComponents(registry);
  sim::RegisterScenarioComponents(registry);
  state_estimation::RegisterComponents(registry);
  state_machine::RegisterComponents(registry);
  motion_control::RegisterComponents(registry);
  impedance_control::RegisterComponents(registry);
  collision::RegisterComponents(registry);
  obstacle_detection::RegisterComponents(registry);
}

}  // namespace activedoor::tools
