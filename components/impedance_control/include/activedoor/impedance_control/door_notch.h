// Stepless door notch of the virtual door impedance (thesis 5.2.4.3, Eq. (5.18), Fig. 5.21):
//   tau_nch = f(|dphi|) (-K_p dphi - K_d phi_dot),  dphi = phi - phi_r
// hooked in at the door's own position phi_r when it comes to rest (|phi_dot| below
// engage_speed for engage_time), wherever that is. It enhances the static friction so that
// residual torques (detent, wind, uncompensated model errors, a gravity estimate that is a
// little off on an inclined car) do not let the door drift. Release: the spring torque grows
// to the breakaway torque tau_b at dphi_b = tau_b / K_p; beyond, the gains fade linearly,
//   f = 1 - (|dphi| - dphi_b) / fade_distance,
// so the holding torque falls continuously from tau_b to zero over fade_distance and the door
// breaks away smoothly; at f = 0 the notch disengages until the door rests again.
#pragma once

#include "activedoor/impedance_control/door_state.h"

namespace activedoor::impedance_control {

struct DoorNotchParams {
  double stiffness = 1500.0;       // [N m/rad] K_p
  double damping = 150.0;          // [N m s/rad] K_d
  double breakaway_torque = 15.0;  // [N m] tau_b, the push that releases the notch
  double fade_distance = 0.02;     // [rad] the holding torque fades to zero over this
  double engage_speed = 0.02;      // [rad/s] standstill below this speed ...
  double engage_time = 0.15;       // [s] ... for this long engages the notch
};

class DoorNotch {
 public:
  explicit DoorNotch(const DoorNotchParams& params) : params_(params) {}

  // One control cycle of dt [s]; `enabled` = the profile's door_notch and no other module that
  // moves the door on its own (locking support) is acting. Returns tau_nch.
  double Step(const DoorState& state, bool enabled, double dt);
  void Reset();

  bool engaged() const { return engaged_; }
  double reference() const { return reference_; }  // [rad] phi_r while engaged
  const DoorNotchParams& params() const { return params_; }

 private:
  DoorNotchParams params_;
  bool engaged_ = false;
  double reference_ = 0.0;
  double still_for_ = 0.0;
};

}  // namespace activedoor::impedance_control
