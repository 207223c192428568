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
// curve would get no braking torque and ride J a_max / K_d above it into the wall.
// phi_stop = min(phi_obs, max_opening) - margin, with phi_obs from the collision check.
//
// Full brake: a_max is the profile's comfort; the drive can brake with a_lim = tau_lim / J
// (about 3.5 rad/s^2 for 50 N m on the BMW door). From the first cycle in which the stopping
// distance at that limit, v t_d + v^2 / (2 a_lim) (t_d: the gate's torque ramp and the
// estimate's delay), reaches the free angle phi_limit - phi, the stop asks for the full brake
// (full_brake()), whatever the profile's curve says. A user who pushes harder than the drive
// can hold still carries the door on, against the full brake from then on.
//
// Wall: a door that went through phi_stop by its own motion (pushed by a user stronger than
// the drive) meets a stiff PD wall whose spring part is limited,
//   tau_wall = K_v (v_r - phi_dot),  v_r = -min(v_ret, (K_w / K_v) (phi - phi_stop))
// i.e. -K_w (phi - phi_stop) - K_v phi_dot near phi_stop, holding at most K_v v_ret against a
// push. It hands no stored energy back: let go, the door is returned towards phi_stop at no
// more than v_ret, braked when it comes back faster (a rebound off the end stop or an
// obstacle), and approaches phi_stop with its speed falling to zero. The correction's travel
// is bounded too: a door pushed more than return_range beyond phi_stop is left where it comes
// to rest (the stop releases). A door that phi_obs moved onto (it did not cross phi_stop) is
// only braked against opening (v_r = 0, never a push or a brake towards closed).
// Rebound guard: once the door has crossed phi_stop faster than v_ret, any closing motion is
// braked (K_v, towards rest) until the door rests for settle_time, also inside phi_stop, for
// at most rebound_time spent inside: energy taken from the door at the stop must not come
// back as a motion towards closed that nobody commanded (a user who pulls the door back at
// once is braked for that long too). While the stop returns or guards (correcting()), the
// other modules that move the door on their own (locking support) stay out.
//
// Sequence: kArmed -> (door at rest at the stop) kHolding for release_time of standstill ->
// kReleased: wall and curve off, a pure damping -K_d phi_dot against opening lets the user
// push the door on into the "unsafe" area (an erroneous collision estimate must not trap the
// door). Retraction (the criterion of Fig. 5.20's dashed branch): the stop never pushes the
// door open. Its brake acts only while phi_dot - v_c(phi) > -fade_in_speed, so once the user
// has braked the door clearly below the curve the braking torque is gone. A user who clearly
// reverses (phi_dot < -retract_speed) ends a hold, and a release once the door is back inside
// phi_stop: the stop re-arms and its hold timer restarts the next time the door rests at it.
// A released stop also re-arms when the door has left the stop zone (phi < phi_stop -
// rearm_distance). A door at rest or closing more than hold_zone beyond phi_stop without
// having crossed it (the obstacle appeared closer than the door) gets the released stop.
#pragma once

#include "activedoor/impedance_control/door_state.h"

namespace activedoor::impedance_control {

struct VariableDoorStopParams {
  double margin = 0.03;            // [rad] phi_stop lies this far before phi_obs
  double wall_stiffness = 3000.0;  // [N m/rad] K_w of the stiff wall
  double wall_damping = 500.0;     // [N m s/rad] K_v: damps the wall (1.2 of critical on the
                                   // BMW door's 14.4 kg m^2) and brakes a rebound
  double return_speed = 0.1;       // [rad/s] v_ret: fastest return towards phi_stop; the wall
                                   // holds K_v v_ret = 50 N m against a push
  double return_range = 0.15;      // [rad] a door pushed farther beyond phi_stop is not returned
  double rebound_time = 1.0;       // [s] the rebound guard's longest brake inside phi_stop
  double settle_time = 0.1;        // [s] at rest this long ends the rebound guard
  double brake_dead_time = 0.015;  // [s] t_d: the gate's 2000 N m/s ramp to 50 N m (12.5 ms
                                   // on average) and the estimate's delay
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

  // door_inertia J [kg m^2] for the deceleration feed-forward; brake_torque [N m] the most
  // the drive brakes with (the command's limit), for the full brake.
  VariableDoorStop(const VariableDoorStopParams& params, double door_inertia, double brake_torque)
      : params_(params), door_inertia_(door_inertia), brake_torque_(brake_torque) {}

  // One control cycle of dt [s]; phi_limit = min(phi_obs, max_opening) [rad]. Returns tau_stp.
  double Step(const DoorState& state, double phi_limit, const DoorStopSettings& settings,
              double dt);
  void Reset();

  // The curve speed v_c(phi) for the stop position phi_stop (5.16).
  static double CurveSpeed(double phi, double phi_stop, double max_deceleration);
  // [rad] v t_d + v^2 / (2 a_lim): how far the door at `speed` [rad/s] travels when the stop
  // asks for the full brake now.
  double FullBrakeDistance(double speed) const;

  Phase phase() const { return phase_; }
  double stop_position() const { return stop_position_; }  // [rad] phi_stop of the last Step
  // The drive must brake at its limit this cycle (the command saturates against opening).
  bool full_brake() const { return full_brake_; }
  // The stop moves or holds the door back on its own (wall return or rebound guard).
  bool correcting() const { return correcting_; }
  bool rebound_guard() const { return guard_; }
  const VariableDoorStopParams& params() const { return params_; }

 private:
  double Deceleration(const DoorState& state, double phi_stop, double v_c) const;
  void UpdatePhase(const DoorState& state, double phi_stop, const DoorStopSettings& set, double dt);
  void UpdateGuard(const DoorState& state, double beyond, double dt);

  VariableDoorStopParams params_;
  double door_inertia_;
  double brake_torque_;
  Phase phase_ = Phase::kArmed;
  bool seen_ = false;  // the first Step after a reset decides whether the door is beyond
  double held_for_ = 0.0;
  double stop_position_ = 0.0;
  double previous_position_ = 0.0;
  double previous_stop_ = 0.0;
  bool crossed_ = false;  // the door went through phi_stop by its own motion (a violation)
  bool guard_ = false;
  double guard_inside_for_ = 0.0;
  double rest_for_ = 0.0;
  bool full_brake_ = false;
  bool correcting_ = false;
};

}  // namespace activedoor::impedance_control
