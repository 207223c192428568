// The virtual door impedance (thesis 5.2.4.3, Eq. (5.14)):
//   tau_imp = tau_stp + tau_dmp + tau_nch + tau_lck + tau_mass
// a superposition of the variable door stop, synthetic damping, stepless door notch and
// locking support, plus the inertia shaping that renders the profile's relative mass:
//   tau_mass = ((1 - m_rel)(1 - w) - c) J phi_ddot
// With the model feed-forward's c J phi_ddot the net acceleration feedback is
// (1 - m_rel) J phi_ddot, so the user feels the inertia m_rel J (Tab. 5.5: 0.6, 1.0, 1.4).
// w is the locking support's weight (0 outside its zone), or 1 while the door stop acts: near
// the lock and at the stop the net acceleration feedback is zero, so neither the seal's hard
// deceleration nor the stop's braking is amplified or fought by the rendered mass.
// No module closes a door on its own: the stop's correction is bounded (its header), and while
// it corrects the locking support, the only module that drives the door towards the latch,
// is held off, so a door pushed back from the stop or rebounding off it comes to rest instead
// of being carried into the lock.
#pragma once

#include "activedoor/impedance_control/door_notch.h"
#include "activedoor/impedance_control/door_state.h"
#include "activedoor/impedance_control/locking_support.h"
#include "activedoor/impedance_control/synthetic_damping.h"
#include "activedoor/impedance_control/user_profile.h"
#include "activedoor/impedance_control/variable_door_stop.h"

namespace activedoor::impedance_control {

struct VirtualDoorImpedanceParams {
  VariableDoorStopParams stop;
  SyntheticDampingParams damping;
  DoorNotchParams notch;
  LockingSupportParams lock;
};

struct ImpedanceTorques {  // [N m] each
  double stop = 0.0;
  double damping = 0.0;
  double notch = 0.0;
  double lock = 0.0;
  double mass = 0.0;
  double Total() const { return stop + damping + notch + lock + mass; }
};

class VirtualDoorImpedance {
 public:
  // door_inertia J [kg m^2]; inertia_compensation c of the model feed-forward; brake_torque
  // [N m] the most the drive brakes with (the command's limit).
  VirtualDoorImpedance(const VirtualDoorImpedanceParams& params, double door_inertia,
                       double inertia_compensation, double brake_torque);

  // phi_obs [rad] from the collision check (+inf: none); dt [s].
  ImpedanceTorques Step(const DoorState& state, double phi_obs, const UserProfile& profile,
                        double dt);
  void Reset();

  const VariableDoorStop& stop() const { return stop_; }
  const DoorNotch& notch() const { return notch_; }
  const LockingSupport& lock() const { return lock_; }
  const SyntheticDamping& damping() const { return damping_; }

 private:
  VariableDoorStop stop_;
  SyntheticDamping damping_;
  DoorNotch notch_;
  LockingSupport lock_;
  double door_inertia_;
  double inertia_compensation_;
};

}  // namespace activedoor::impedance_control
