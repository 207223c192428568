#include "activedoor/impedance_control/virtual_door_impedance.h"

#include <algorithm>

namespace activedoor::impedance_control {

VirtualDoorImpedance::VirtualDoorImpedance(const VirtualDoorImpedanceParams& params,
                                           double door_inertia, double inertia_compensation,
                                           double brake_torque)
    : stop_(params.stop, door_inertia, brake_torque),
      damping_(params.damping),
      notch_(params.notch),
      lock_(params.lock, door_inertia),
      door_inertia_(door_inertia),
      inertia_compensation_(inertia_compensation) {}

void VirtualDoorImpedance::Reset() {
  stop_.Reset();
  notch_.Reset();
  lock_.Reset();
}

ImpedanceTorques VirtualDoorImpedance::Step(const DoorState& s, double phi_obs,
                                            const UserProfile& profile, double dt) {
  ImpedanceTorques t;
  const double limit = std::min(phi_obs, profile.max_opening);
  t.stop = stop_.Step(s, limit,
                      {.max_deceleration = profile.max_deceleration,
                       .stop_damping = profile.stop_damping,
                       .release_time = profile.release_time},
                      dt);
  t.damping = damping_.Torque(s.velocity, profile.damping);
  t.lock = lock_.Step(s, !stop_.correcting());
  t.notch = notch_.Step(s, profile.door_notch && !lock_.engaged(), dt);
  // Where the locking support has taken over, the seal's large deceleration must not be
  // amplified by acceleration feedback: the net feedback fades to zero with its weight. While
  // the door stop brakes, the same: a heavy rendering would otherwise push against the brake.
  const double w = t.stop != 0.0 ? 1.0 : lock_.weight();
  t.mass = ((1.0 - profile.relative_mass) * (1.0 - w) - inertia_compensation_) * door_inertia_ *
           s.acceleration;
  return t;
}

}  // namespace activedoor::impedance_control
