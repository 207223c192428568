// The in-process CAN buses a deployment's components name in their can_interface parameter
// ("inproc:<name>"), created and registered while this object lives, so components of one
// process share a bus: the world and the hal of a live door without vcan, or a whole lock-step
// door.
#pragma once

#include <memory>
#include <vector>

#include "activedoor/can/in_process_bus.h"
#include "activedoor/hal/in_process_buses.h"
#include "deployment.h"

namespace activedoor::tools {

class DeploymentBuses {
 public:
  explicit DeploymentBuses(const Deployment& d);

 private:
  std::vector<std::unique_ptr<can::InProcessBus>> buses_;
  std::vector<std::unique_ptr<hal::ScopedInProcessBus>> registrations_;
};

}  // namespace activedoor::tools
