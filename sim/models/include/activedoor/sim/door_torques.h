// The torque terms acting on a swing door's one DOF (thesis Eq. (4.3)-(4.4)), for logging,
// plots and tests.
#pragma once

namespace activedoor::sim {

// All in [N m], positive in the opening direction.
struct DoorTorques {
  double detent = 0.0;       // tau_D, conservative part (mean of both directions)
  double gravity = 0.0;      // tau_G, Eq. (4.5)
  double ventilation = 0.0;  // tau_V, Eq. (4.6)
  double packing = 0.0;      // tau_P
  double end_stop = 0.0;     // tau_E
  double friction = 0.0;     // tau_F applied: hinge + detent hysteresis + actuator dry friction
  double actuator = 0.0;     // tau_A (without its dry friction, which is in `friction`)
  double user = 0.0;         // tau_U
  double contact = 0.0;      // obstacles the door touches (door_contact.h)

  double Internal() const {
    return detent + gravity + ventilation + packing + end_stop + friction + actuator;
  }
  double Total() const { return Internal() + user + contact; }
};

}  // namespace activedoor::sim
