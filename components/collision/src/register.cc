#include "activedoor/collision/register.h"

#include "activedoor/collision/collision_component.h"

namespace activedoor::collision {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<CollisionComponent>(
      "perception.collision",
      "collision check of the door hull against the sensed obstacle_set: collision_state "
      "(phi_obs, danger level) and clamping_warning"));
}

}  // namespace activedoor::collision
