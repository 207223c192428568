#include "activedoor/state_estimation/register.h"

#include "activedoor/state_estimation/state_estimator.h"

namespace activedoor::state_estimation {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<StateEstimator>(
      "door.state_estimation",
      "EKF of door angle, velocity, acceleration and the external torque, per sensor frame"));
}

}  // namespace activedoor::state_estimation
