// Locking support of the virtual door impedance (thesis 5.2.4.3, Eq. (5.19)):
//   tau_lck = g(phi) K_d (phi_dot_r - phi_dot)
// a pure velocity feedback that, while the door closes inside the lock zone, shapes its speed
// so that it reaches the lock (phi = 0) inside the lock's speed window [v_min, v_max]: too
// slow and the lock does not catch, too fast and it is loud and wears. The seal (packing)
// takes energy between first contact and the latch that the nominal door model does not
// know, so the reference approach speed carries it:
//   phi_dot_r = -sqrt(v_mid^2 + 2 E_seal / J),  v_mid = (v_min + v_max) / 2
// (v_mid at the latch if the seal takes E_seal). g ramps from 0 at the zone's edge to 1 over
// ramp_distance so the torque appears continuously. It engages only while closing
// (phi_dot < -engage_speed) and only within the zone; it lets go when the door reopens,
// reaches the latch, or comes to rest short of it (below engage_speed / 2). It completes a
// closing the user started, never one that another module caused: while `permitted` is false
// (the door stop returns the door or brakes its rebound) it neither engages nor acts.
#pragma once

#include "activedoor/impedance_control/door_state.h"

namespace activedoor::impedance_control {

struct LockingSupportParams {
  double speed_min = 0.1;        // [rad/s] lock's speed window at phi = 0, lower end
  double speed_max = 0.6;        // [rad/s] upper end
  double seal_energy = 1.5;      // [J] the seal's work between contact and latch
  double zone = 0.15;            // [rad] the support acts below this angle
  double ramp_distance = 0.05;   // [rad] gain ramp at the zone's edge
  double gain = 300.0;           // [N m s/rad] K_d
  double engage_speed = 0.03;    // [rad/s] closing faster than this engages it
  double latch_tolerance = 0.0;  // [rad] at or below this angle the door is in the lock
};

class LockingSupport {
 public:
  LockingSupport(const LockingSupportParams& params, double door_inertia)
      : params_(params), door_inertia_(door_inertia) {}

  double Step(const DoorState& state, bool permitted = true);
  void Reset() {
    engaged_ = false;
    weight_ = 0.0;
  }

  double ReferenceSpeed() const;  // [rad/s] phi_dot_r < 0
  bool engaged() const { return engaged_; }
  // g(phi) while engaged, else 0: how far the support has taken over the door [0, 1].
  double weight() const { return engaged_ ? weight_ : 0.0; }
  const LockingSupportParams& params() const { return params_; }

 private:
  LockingSupportParams params_;
  double door_inertia_;
  bool engaged_ = false;
  double weight_ = 0.0;
};

}  // namespace activedoor::impedance_control
