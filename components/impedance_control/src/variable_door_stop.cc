#include "activedoor/impedance_control/variable_door_stop.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

double VariableDoorStop::CurveSpeed(double phi, double phi_stop, double max_deceleration) {
  return phi < phi_stop ? std::sqrt(2.0 * max_deceleration * (phi_stop - phi)) : 0.0;
}

double VariableDoorStop::Deceleration(const DoorState& s, double phi_stop, double v_c) const {
  if (s.velocity <= 0.0 || s.position >= phi_stop) return 0.0;
  const double fade =
      std::clamp((s.velocity - v_c + params_.fade_in_speed) / params_.fade_in_speed, 0.0, 1.0);
  if (fade == 0.0) return 0.0;
  const double distance = std::max(phi_stop - s.position, 1e-6);
  const double needed =
      std::min(s.velocity * s.velocity / (2.0 * distance), params_.max_feed_forward_deceleration);
  return -fade * door_inertia_ * needed;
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
  return brake + wall + Deceleration(s, phi_stop, v_c);
}

}  // namespace activedoor::impedance_control
