#include "activedoor/impedance_control/locking_support.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

double LockingSupport::ReferenceSpeed() const {
  const double mid = 0.5 * (params_.speed_min + params_.speed_max);
  return -std::sqrt(mid * mid + 2.0 * params_.seal_energy / door_inertia_);
}

double LockingSupport::Step(const DoorState& s) {
  const LockingSupportParams& p = params_;
  if (s.position >= p.zone || s.velocity > 0.0) {
    engaged_ = false;
    return 0.0;
  }
  if (!engaged_ && s.velocity < -p.engage_speed) engaged_ = true;
  if (!engaged_) return 0.0;
  const double ramp = std::clamp((p.zone - s.position) / p.ramp_distance, 0.0, 1.0);
  return ramp * p.gain * (ReferenceSpeed() - s.velocity);
}

}  // namespace activedoor::impedance_control
