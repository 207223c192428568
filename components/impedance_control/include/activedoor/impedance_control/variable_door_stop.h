// Variable door stop of the virtual door impedance (thesis 5.2.4.3, Eq. (5.16)-(5.17),
// Fig. 5.20). The deceleration curve
//   v_c(phi) = sqrt(2 a_max (phi_stop - phi))   (0 at and beyond phi_stop)          (5.16)
// through the end state (phi_stop, 0) splits the state space: below it the door moves freely,
// beyond it (phi_dot > v_c) the stop brakes the door onto the curve with the stop damping,
//   tau_brake = -K_d (phi_dot - v_c(phi))          while phi_dot > v_c(phi)         (5.17)
// (a PD on the reference state (phi, v_c(phi)) whose position error is zero by construction),
// plus the feed-forward of the deceleration that brings the door from its state to rest at
// phi_stop, tau_dec = -J phi_dot^2 / (2 (phi_stop - phi)) (= -J a_max on the curve; faded in
// over fade_in_speed below the curve so the torque does not jump): without it a door on the
// curve would get no braking torque and ride J a_max / K_d above it into the wall. A stiff
// wall tau_wall = -K_w (phi - phi_stop) counteracts a violation of phi_stop.
// phi_stop = min(phi_obs, max_opening) - margin, with phi_obs from the collision check.
// Sequence: kArmed -> (door comes to rest at the stop) kHolding for release_time -> kReleased:
// wall and curve off, a pure damping -K_d phi_dot against opening lets the user push the door
// on into the "unsafe" area (an erroneous collision estimate must not trap the door).
// Retraction (the criterion of Fig. 5.20's dashed branch): the stop never pushes the door
// open. Its brake acts only while phi_dot - v_c(phi) > -fade_in_speed, so once the user has
// braked the door clearly below the curve the braking torque is gone (it retracts
// continuously; no PD pulls the door back onto the curve). A user who clearly reverses
// (phi_dot < -retract_speed) ends a hold or a release: the stop re-arms and its hold timer
// restarts the next time the door rests at it. A released stop also re-arms when the door
// has left the stop zone (phi < phi_stop - rearm_distance).
// A door that is already beyond phi_stop when the stop first sees it (the obstacle appeared
// closer than the door) gets only the released stop's damping, never a wall pushing it shut.
#pragma once

#include "activedoor/impedance_control/door_state.h"

namespace activedoor::impedance_control {

struct VariableDoorStopParams {
  double margin = 0.03;            // [rad] phi_stop lies this far before phi_obs
  double wall_stiffness = 3000.0;  // [N m/rad] K_w of the stiff wall
  double standstill_speed = 0.03;  // [rad/s] "at rest at the stop" below this speed
  double hold_zone = 0.05;         // [rad] ... within this distance before phi_stop
  double retract_speed = 0.1;      // [rad/s] Delta phi_dot: closing faster than this retracts
  double rearm_distance = 0.05;    // [rad] a released stop re-arms below phi_stop - this
  double fade_in_speed = 0.1;      // [rad/s] the deceleration feed-forward fades in below v_c
  double max_feed_forward_deceleration = 20.0;  // [rad/s^2] cap of that feed-forward
};

struct DoorStopSettings {          // from the user profile
  double max_deceleration = 1.75;  // [rad/s^2] a_max
  double stop_damping = 150.0;     // [Nms/rad] K_d
  double release_time = 0.5;       // [s]
};

class VariableDoorStop {
 public:
  enum class Phase { kArmed, kHolding, kReleased };

  // door_inertia J [kg m^2] for the deceleration feed-forward.
  VariableDoorStop(const VariableDoorStopParams& params, double door_inertia)
      : params_(params), door_inertia_(door_inertia) {}

  // One control cycle of dt [s]; phi_limit = min(phi_obs, max_opening) [rad]. Returns tau_stp.
  double Step(const DoorState& state, double phi_limit, const DoorStopSettings& settings,
              double dt);
  void Reset();

  // The curve speed v_c(phi) for the stop position phi_stop (5.16).
  static double CurveSpeed(double phi, double phi_stop, double max_deceleration);

  Phase phase() const { return phase_; }
  double stop_position() const { return stop_position_; }  // [rad] phi_stop of the last Step
  const VariableDoorStopParams& params() const { return params_; }

 private:
  double Deceleration(const DoorState& state, double phi_stop, double v_c) const;

  VariableDoorStopParams params_;
  double door_inertia_;
  Phase phase_ = Phase::kArmed;
  bool seen_ = false;  // the first Step after a reset decides whether the door is beyond
  double held_for_ = 0.0;
  double stop_position_ = 0.0;
};

}  // namespace activedoor::impedance_control
