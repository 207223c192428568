#include "activedoor/impedance_control/variable_door_stop.h"

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {

double VariableDoorStop::CurveSpeed(double phi, double phi_stop, double max_deceleration) {
  return phi < phi_stop ? std::sqrt(2.0 * max_deceleration * (phi_stop - phi)) : 0.0;
}

double VariableDoorStop::FullBrakeDistance(double speed) const {
  const double v = std::max(0.0, speed);
  const double a_lim = brake_torque_ / door_inertia_;
  return v * params_.brake_dead_time + v * v / (2.0 * a_lim);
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
  crossed_ = false;
  guard_ = false;
  guard_inside_for_ = 0.0;
  rest_for_ = 0.0;
  full_brake_ = false;
  correcting_ = false;
}

void VariableDoorStop::UpdatePhase(const DoorState& s, double phi_stop, const DoorStopSettings& set,
                                   double dt) {
  const VariableDoorStopParams& p = params_;
  const double beyond = s.position - phi_stop;
  const bool still = std::abs(s.velocity) < p.standstill_speed;
  if (!seen_) {
    seen_ = true;
    if (beyond > 0.0) phase_ = Phase::kReleased;
  } else if (phase_ != Phase::kReleased && previous_position_ <= previous_stop_ &&
             s.position > previous_stop_ && beyond > 0.0) {
    // The door went through the stop line by its own motion: a violation, not a new obstacle.
    // Faster than a return would move it, it may come back off whatever stops it: guard that.
    crossed_ = true;
    if (s.velocity > p.return_speed) {
      guard_ = true;
      guard_inside_for_ = 0.0;
      rest_for_ = 0.0;
    }
  } else if (phase_ == Phase::kArmed && !crossed_ && beyond > p.hold_zone && s.velocity <= 0.0 &&
             held_for_ == 0.0) {
    // phi_obs jumped below a door at rest or closing: no wall behind the door.
    phase_ = Phase::kReleased;
  }
  // Pushed farther than a bounded correction may bring it back: it stays where it comes to rest.
  if (phase_ != Phase::kReleased && crossed_ && beyond > p.return_range &&
      s.velocity < p.standstill_speed) {
    phase_ = Phase::kReleased;
  }
  if (beyond <= 0.0 || phase_ == Phase::kReleased) crossed_ = false;

  // Reversing clearly (faster than retract_speed) ends a hold, and a release once inside.
  const bool reversing = s.velocity < -p.retract_speed;
  switch (phase_) {
    case Phase::kArmed:
      if (s.position >= phi_stop - p.hold_zone && still) {
        phase_ = Phase::kHolding;
        held_for_ = 0.0;
      }
      break;
    case Phase::kHolding:
      // The hold lasts release_time of standstill: a door still being returned, or pushed on
      // by a user stronger than the drive, keeps its wall.
      if (still) held_for_ += dt;
      if (reversing || s.position < phi_stop - p.hold_zone) {
        phase_ = Phase::kArmed;
        held_for_ = 0.0;
      } else if (held_for_ >= set.release_time) {
        phase_ = Phase::kReleased;
      }
      break;
    case Phase::kReleased:
      if (s.position < phi_stop - p.rearm_distance || (reversing && beyond <= 0.0)) {
        phase_ = Phase::kArmed;
        held_for_ = 0.0;
      }
      break;
  }
}

void VariableDoorStop::UpdateGuard(const DoorState& s, double beyond, double dt) {
  if (!guard_) return;
  rest_for_ = std::abs(s.velocity) < params_.standstill_speed ? rest_for_ + dt : 0.0;
  if (beyond <= 0.0) guard_inside_for_ += dt;
  if (rest_for_ >= params_.settle_time || guard_inside_for_ >= params_.rebound_time) {
    guard_ = false;
  }
}

double VariableDoorStop::Step(const DoorState& s, double phi_limit, const DoorStopSettings& set,
                              double dt) {
  const VariableDoorStopParams& p = params_;
  stop_position_ = phi_limit - p.margin;
  const double phi_stop = stop_position_;
  UpdatePhase(s, phi_stop, set, dt);
  const double beyond = s.position - phi_stop;
  UpdateGuard(s, beyond, dt);
  previous_position_ = s.position;
  previous_stop_ = phi_stop;

  const bool wall = phase_ != Phase::kReleased && beyond > 0.0;
  // Full brake once the drive's own stopping distance reaches the free angle to phi_limit.
  full_brake_ = phase_ != Phase::kReleased && s.velocity > p.standstill_speed &&
                FullBrakeDistance(s.velocity) >= phi_limit - s.position;
  double torque = 0.0;
  if (phase_ == Phase::kReleased) {
    torque = -set.stop_damping * std::max(0.0, s.velocity);
  } else if (wall) {
    // Only a door that went through the stop is returned; one that phi_obs moved onto is
    // braked against opening, never pushed or held towards closed.
    const double return_speed =
        crossed_ ? -std::min(p.return_speed, p.wall_stiffness / p.wall_damping * beyond) : 0.0;
    torque = p.wall_damping * (return_speed - s.velocity);
    if (!crossed_) torque = std::min(torque, 0.0);
  } else {
    const double v_c = CurveSpeed(s.position, phi_stop, set.max_deceleration);
    const double brake = -set.stop_damping * std::max(0.0, s.velocity - v_c);
    torque = brake + Deceleration(s, phi_stop, v_c);
  }
  // The rebound guard brakes a closing motion towards rest (the wall already does beyond).
  if (guard_ && !wall) torque += p.wall_damping * std::max(0.0, -s.velocity);
  correcting_ = guard_ || (wall && crossed_);
  return torque;
}

}  // namespace activedoor::impedance_control
