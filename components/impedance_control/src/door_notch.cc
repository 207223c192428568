#include "activedoor/impedance_control/door_notch.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

void DoorNotch::Reset() {
  engaged_ = false;
  still_for_ = 0.0;
}

double DoorNotch::Step(const DoorState& s, bool enabled, double dt) {
  const DoorNotchParams& p = params_;
  if (!enabled) {
    Reset();
    return 0.0;
  }
  if (!engaged_) {
    still_for_ = std::abs(s.velocity) < p.engage_speed ? still_for_ + dt : 0.0;
    if (still_for_ < p.engage_time) return 0.0;
    engaged_ = true;
    reference_ = s.position;
  }
  const double displacement = s.position - reference_;
  const double breakaway = p.breakaway_torque / p.stiffness;
  const double excess = std::abs(displacement) - breakaway;
  if (excess <= 0.0) return -p.stiffness * displacement - p.damping * s.velocity;
  const double fade = 1.0 - excess / p.fade_distance;
  if (fade <= 0.0) {
    Reset();
    return 0.0;
  }
  return fade * (-std::copysign(p.breakaway_torque, displacement) - p.damping * s.velocity);
}

}  // namespace activedoor::impedance_control
