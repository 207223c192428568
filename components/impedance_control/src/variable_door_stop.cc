#include "activedoor/impedance_control/variable_door_stop.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

double VariableDoorStop::CurveSpeed(double phi, double phi_stop, double max_deceleration) {
  return phi < phi_stop ? std::sqrt(2.0 * max_deceleration * (phi_stop - phi)) : 0.0;
}

void VariableDoorStop::Reset() {
  phase_ = Phase::kArmed;
  seen_ = false;
  held_for_ = 0.0;
}

double VariableDoorStop::Step(const DoorState& s, double phi_limit, const DoorStopSettings& set,
                              double dt) {
  const VariableDoorStopParams& p = params_;
  stop_position_ = phi_limit - p.margin;
  const double phi_stop = stop_position_;
  const double v_c = CurveSpeed(s.position, phi_stop, set.max_deceleration);
  const double velocity_error = s.velocity - v_c;

  if (!seen_) {
    seen_ = true;
    if (s.position > phi_stop) phase_ = Phase::kReleased;
  } else if (phase_ == Phase::kArmed && s.position > phi_stop && s.velocity <= 0.0 &&
             held_for_ == 0.0 && s.position > phi_stop + p.hold_zone) {
    // phi_obs jumped below a door at rest or closing: no wall behind the door.
    phase_ = Phase::kReleased;
  }

  // Reversing clearly (faster than retract_speed) ends a hold or a release.
  const bool reversing = s.velocity < -p.retract_speed;
  switch (phase_) {
    case Phase::kArmed:
      if (s.position >= phi_stop - p.hold_zone && std::abs(s.velocity) < p.standstill_speed) {
        phase_ = Phase::kHolding;
        held_for_ = 0.0;
      }
      break;
    case Phase::kHolding:
      held_for_ += dt;
      if (reversing || s.position < phi_stop - p.hold_zone) {
        phase_ = Phase::kArmed;
        held_for_ = 0.0;
      } else if (held_for_ >= set.release_time) {
        phase_ = Phase::kReleased;
      }
      break;
    case Phase::kReleased:
      if (s.position < phi_stop - p.rearm_distance || reversing) {
        phase_ = Phase::kArmed;
        held_for_ = 0.0;
      }
      break;
  }

  if (phase_ == Phase::kReleased) return -set.stop_damping * std::max(0.0, s.velocity);
  const double brake = -set.stop_damping * std::max(0.0, velocity_error);
  const double wall = -p.wall_stiffness * std::max(0.0, s.position - phi_stop);
  return brake + wall;
}

}  // namespace activedoor::impedance_control
