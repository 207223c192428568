// Trajectory planning of the automatic door motion (thesis 5.2.3.2): from the current state
// (phi0, phidot0) to an end state (phie, phidote) within |phidot| <= max_velocity and
// |phiddot| <= max_acceleration, and never beyond the collision-free bound phi_obs - margin in
// the opening direction.
//
// The plans are time-optimal under those two limits: accelerate at the limit, cruise at the
// speed limit if the distance allows (trapezoid, else triangle), decelerate at the limit. The
// velocity is continuous, the acceleration steps by at most 2 max_acceleration (a torque step
// of J * max_acceleration = 14 N m for the nominal door at 1 rad/s^2), which the door's
// compliance and the drive's current loop smooth. A start velocity beyond the limit (limits
// lowered while moving, e.g. push speed) is first brought to the limit at max_acceleration,
// and a start that cannot stop before the goal decelerates at the limit through zero and
// comes back, so every plan starts exactly at the given state: replanning from the running
// reference keeps the reference continuous in position and velocity.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "activedoor/motion_control/trajectory.h"

namespace activedoor::motion_control {

struct TrajectoryLimits {
  double max_velocity = 0.6;      // [rad/s] > 0
  double max_acceleration = 1.0;  // [rad/s^2] > 0
};

// Empty when the limits are usable, else which one is wrong and why.
std::string ValidateLimits(const TrajectoryLimits& limits);

struct PlanRequest {
  MotionState from;            // where the reference starts (the running reference on a replan)
  double start_time = 0.0;     // [s]
  double goal_position = 0.0;  // [rad] phi_e
  double goal_velocity = 0.0;  // [rad/s] phidot_e, clipped to the speed limit
  // [rad] phi_obs - margin: the reference must not exceed it. +inf: no obstacle.
  double upper_bound = std::numeric_limits<double>::infinity();
  // A bound that moves on (a moving obstacle): its rate [rad/s] (BoundRateEstimator) and the
  // longest time [s] until its next value. With a rate > 0 and the goal beyond the bound the
  // plan follows it instead of stopping on it (see PlanFollow).
  double bound_rate = 0.0;
  double bound_refresh = 0.0;
  double from_acceleration = 0.0;  // [rad/s^2] of the running reference on a replan
  // An opening: a door at rest whose bound came to lie behind it (an obstacle moved onto it) is
  // held, and PlanBrake rests where it stops instead of turning back to the bound; moving the
  // door back closed is for a command of the user's, with clamping protection.
  bool forward_only = false;
};

struct PlanResult {
  Trajectory trajectory;
  bool goal_limited = false;  // the goal lay beyond the bound and was moved onto it
  // False when the start state cannot stop before the bound even at the acceleration limit:
  // the plan then decelerates at the limit, passes the bound and comes back. A start already
  // beyond the bound counts as honoured as long as the plan goes no further.
  bool bound_honoured = true;
  double bound_overshoot = 0.0;  // [rad] >= 0, how far the reference passes the bound
};

class TrajectoryPlanner {
 public:
  explicit TrajectoryPlanner(const TrajectoryLimits& limits = {});

  const TrajectoryLimits& limits() const { return limits_; }

  // The time-optimal transition to (goal_position, goal_velocity), the goal limited to the
  // bound. A goal velocity pointing beyond the bound is set to zero when the goal is on it.
  // A goal beyond a bound that moves on (bound_rate > 0) is followed: PlanFollow; one that
  // comes closer (bound_rate < 0) is anticipated: PlanAhead.
  PlanResult Plan(const PlanRequest& request) const;

  // Following a bound that moves on at vf = min(bound_rate, max_velocity) and is renewed every
  // bound_refresh. Stopping on each new value would make a stop-go at the refresh rate with
  // acceleration steps of 2 max_acceleration (the door reaches the old bound, brakes, the bound
  // moves, it accelerates again). Instead the plan aims at the entry of a follow zone behind
  // the bound,
  //   entry = bound - vf^2 / (2 a) - vf bound_refresh,
  // enters it at vf, cruises through it for one refresh and only then brakes at the limit to
  // rest on the bound. Had the bound stopped, the door stops on it; has it moved on by
  // vf bound_refresh, the replan finds the door at the new entry at vf and it cruises on. The
  // way to the entry: time-optimal from far (a start, a catch-up at max_velocity), else with
  // the gentlest constant acceleration that meets it at vf, so that a replan never
  // re-accelerates a door that is braking towards the follow speed. Inside the zone (or too
  // fast to meet its entry at vf): to rest on the bound at most at vf. Every plan ends at rest
  // no further than the bound, and the reference never exceeds it.
  PlanResult PlanFollow(const PlanRequest& request) const;

  // An approaching bound (bound_rate < 0, an obstacle coming towards the door): the plan stops
  // where the bound will be when the door has come to rest, bound + rate (t_rest +
  // bound_refresh), so that the replans on its next values find the door on the same braking
  // curve instead of braking harder each time. Empty when that does not limit the goal or the
  // door is past it already (then the plan to the bound as it is).
  std::optional<PlanResult> PlanAhead(const PlanRequest& request) const;

  // The closing approach to the latch: at the limits to the latch angle, arriving there with
  // -closing_speed (fast enough for the lock to engage through the seal), then decelerating at
  // the limit to rest closing_speed^2 / (2 max_acceleration) below the latch, so the
  // reference ends at rest even when the lock does not catch the door. A closing speed above
  // max_velocity (the slow push modes) is reached by accelerating at the limit just before
  // the latch; the motion before that keeps to max_velocity.
  PlanResult PlanLatchApproach(const PlanRequest& request, double closing_speed) const;

  // The bound has come closer than another plan can stop (bound_honoured false): brakes at
  // once with the gentlest constant deceleration up to max_acceleration that comes to rest on
  // the bound (or on the goal, if lower); if even max_acceleration cannot, brakes at it, passes
  // the bound and comes back to it. Never accelerates towards the bound first, as a time-optimal
  // plan with the higher limit would. A door not opening (from.velocity <= 0) gets Plan().
  PlanResult PlanBrake(const PlanRequest& request) const;

  // A smooth stop from `from` at max_acceleration, then rest.
  Trajectory PlanStop(const MotionState& from, double start_time) const;

  // [rad] signed distance to rest at max_acceleration: v |v| / (2 max_acceleration).
  double BrakingDistance(double velocity) const;

 private:
  // Appends the time-optimal pieces from `traj`'s end state to (goal, goal_velocity) under the
  // speed limit v_max.
  void AppendTransition(Trajectory& traj, double goal, double goal_velocity, double v_max) const;
  PlanResult Finish(Trajectory traj, bool goal_limited, double upper_bound) const;

  TrajectoryLimits limits_;
};

}  // namespace activedoor::motion_control
