#include "activedoor/impedance_control/model_feed_forward.h"

namespace activedoor::impedance_control {

FeedForwardTorques ModelFeedForward::Torque(const DoorState& s) const {
  return {.gravity = -model_.GravityTorque(s.position, s.inclination),
          .inertia = params_.inertia_compensation * model_.inertia() * s.acceleration};
}

}  // namespace activedoor::impedance_control
