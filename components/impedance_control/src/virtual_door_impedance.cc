#include "activedoor/impedance_control/virtual_door_impedance.h"

#include <algorithm>

namespace activedoor::impedance_control {

VirtualDoorImpedance::VirtualDoorImpedance(const VirtualDoorImpedanceParams& params,
                                           double door_inertia, double inertia_compensation)
    : stop_(params.stop),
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
  t.lock = lock_.Step(s);
  t.notch = notch_.Step(s, profile.door_notch && !lock_.engaged(), dt);
  t.mass = (1.0 - inertia_compensation_ - profile.relative_mass) * door_inertia_ * s.acceleration;
  return t;
}

}  // namespace activedoor::impedance_control
