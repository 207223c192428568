#include "activedoor/motion_control/register.h"

#include "activedoor/motion_control/motion_control.h"

namespace activedoor::motion_control {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<MotionControl>(
      "door.motion_control",
      "automatic door motion: trajectory to the goal within phi_obs, feedback-linearising PD, "
      "emergency bang-bang stop, tracking-error monitor"));
}

}  // namespace activedoor::motion_control
