// What every part of the impedance law reads about the door in one control cycle.
#pragma once

#include "activedoor/door_model/swing_door_model.h"

namespace activedoor::impedance_control {

// The estimated door state (door_estimate), opening positive.
struct DoorState {
  double position = 0.0;                // [rad] phi, 0 = closed (latch)
  double velocity = 0.0;                // [rad/s] phi_dot
  double acceleration = 0.0;            // [rad/s^2] phi_ddot (the inertia terms need it, 5.2.4.2)
  door_model::Inclination inclination;  // vehicle pitch and roll the estimate used
};

}  // namespace activedoor::impedance_control
