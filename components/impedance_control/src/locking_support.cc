#include "activedoor/impedance_control/locking_support.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

double LockingSupport::ReferenceSpeed() const {
  const double mid = 0.5 * (params_.speed_min + params_.speed_max);
  return -std::sqrt(mid * mid + 2.0 * params_.seal_energy / door_inertia_);
}

double LockingSupport::Step(const DoorState& s, bool permitted) {
  const LockingSupportParams& p = params_;
  // Off outside the zone, when reopening, at the latch (the lock holds the door), when the
  // door has come to rest short of it (pulling it in is the cinch's job, not ours) and while
  // the door moves by another module's doing rather than the user's.
  const bool at_rest = std::abs(s.velocity) < 0.5 * p.engage_speed;
  if (!permitted || s.position >= p.zone || s.velocity > 0.0 || s.position <= p.latch_tolerance ||
      (engaged_ && at_rest)) {
    engaged_ = false;
    weight_ = 0.0;
    return 0.0;
  }
  if (!engaged_ && s.velocity < -p.engage_speed) engaged_ = true;
  if (!engaged_) return 0.0;
  weight_ = std::clamp((p.zone - s.position) / p.ramp_distance, 0.0, 1.0);
  return weight_ * p.gain * (ReferenceSpeed() - s.velocity);
}

}  // namespace activedoor::impedance_control
