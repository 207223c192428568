#include "activedoor/impedance_control/register.h"

#include "activedoor/impedance_control/impedance_control_component.h"

namespace activedoor::impedance_control {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<ImpedanceControlComponent>(
      "door.impedance_control",
      "manual operation: virtual door impedance + model feed-forward -> hinge torque command"));
}

}  // namespace activedoor::impedance_control
