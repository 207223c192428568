// The planner against a bound phi_obs that a moving obstacle moves every 100 ms, replanned
// from the running reference on each new value as door.motion_control does, with the bound's
// rate from BoundRateEstimator; and the estimator on its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "activedoor/motion_control/bound_rate_estimator.h"
#include "activedoor/motion_control/trajectory_planner.h"

namespace activedoor::motion_control {
namespace {

constexpr double kAmax = 1.0;      // [rad/s^2] the automatic acceleration limit
constexpr double kVmax = 0.6;      // [rad/s]
constexpr double kRefresh = 0.1;   // [s] the collision check's period for moving obstacles
constexpr double kQuantum = 2e-3;  // [rad] its angular resolution
constexpr double kDt = 1e-3;       // [s] control cycle
constexpr double kTol = 1e-9;

// A bound moving at `rate` from `start`, renewed every kRefresh and rounded to kQuantum, as
// the collision check publishes it; standing still from `until` on.
double Bound(double t, double start, double rate, double until = 1e9) {
  const double renewed = kRefresh * std::floor(std::min(t, until) / kRefresh + 1e-9);
  return kQuantum * std::round((start + rate * renewed) / kQuantum);
}

// The speed's local minima, counted when the speed falls by more than `hysteresis` from a
// maximum and rises by as much again: a stop-go pulse.
class DipCounter {
 public:
  explicit DipCounter(double hysteresis) : hysteresis_(hysteresis) {}
  void Add(double v) {
    if (!falling_) {
      high_ = std::max(high_, v);
      if (v < high_ - hysteresis_) {
        falling_ = true;
        low_ = v;
      }
    } else {
      low_ = std::min(low_, v);
      if (v > low_ + hysteresis_) {
        ++dips_;
        falling_ = false;
        high_ = v;
      }
    }
  }
  int dips() const { return dips_; }

 private:
  double hysteresis_;
  bool falling_ = false;
  double high_ = -1e9;
  double low_ = 0.0;
  int dips_ = 0;
};

struct FollowRun {
  double worst_excess = -1e9;  // [rad] max over time of reference - bound
  double worst_acceleration = 0.0;
  double worst_speed = 0.0;
  int dips = 0;               // stop-go pulses of the reference speed
  double slowest_late = 1e9;  // [rad/s] lowest reference speed in [late_from, stop_at)
  ReferenceState last;
  double last_bound = 0.0;
};

// Opens from rest at 0.05 rad towards 1.2 rad behind the bound for `duration` s, replanning
// on every new bound value the way door.motion_control does.
FollowRun Follow(double start, double rate, double duration, double until = 1e9,
                 double late_from = 1e9) {
  const TrajectoryPlanner planner({.max_velocity = kVmax, .max_acceleration = kAmax});
  BoundRateEstimator estimator;
  // The estimator has watched the obstacle before the door is asked to open.
  for (double t = -0.5; t < 0.0; t += kDt) estimator.Update(t, Bound(t, start, rate, until));
  Trajectory traj = Trajectory::Hold({0.05, 0.0}, 0.0);
  double planned_for = std::nan("");
  FollowRun run;
  DipCounter dips(0.02);
  for (double t = 0.0; t < duration; t += kDt) {
    const double bound = Bound(t, start, rate, until);
    estimator.Update(t, bound);
    if (!(bound == planned_for)) {
      const ReferenceState at = traj.Sample(t);
      const PlanResult plan = planner.Plan({.from = {at.position, at.velocity},
                                            .start_time = t,
                                            .goal_position = 1.2,
                                            .upper_bound = bound,
                                            .bound_rate = estimator.rate(),
                                            .bound_refresh = 1.5 * estimator.refresh_interval(),
                                            .from_acceleration = at.acceleration});
      traj = plan.trajectory;
      planned_for = bound;
    }
    const ReferenceState r = traj.Sample(t);
    run.worst_excess = std::max(run.worst_excess, r.position - bound);
    run.worst_acceleration = std::max(run.worst_acceleration, std::abs(r.acceleration));
    run.worst_speed = std::max(run.worst_speed, std::abs(r.velocity));
    if (t >= late_from && t < until) run.slowest_late = std::min(run.slowest_late, r.velocity);
    dips.Add(r.velocity);
    run.last = r;
    run.last_bound = bound;
  }
  run.dips = dips.dips();
  return run;
}

// A person walking away at 0.1 m/s: phi_obs grows by 8 mrad every 100 ms (0.08 rad/s). Before,
// each new value was a new rest-to-rest goal: the reference braked to it at the limit, then
// sped up again when the next came, a stop-go at 10 Hz with acceleration steps of 2 a_max.
// Now it catches up once at the limits and then cruises at the bound's pace: no dip of its
// speed deeper than 0.02 rad/s (the door's standstill speed), never slower than half the pace
// once caught up, never past the bound, accelerations within the limit.
TEST(MovingBound, ABoundThatMovesOnEvery100msIsFollowedWithoutStopGo) {
  const double rate = 0.08;
  const FollowRun run = Follow(0.42, rate, 5.0, 1e9, /*late_from=*/2.0);
  EXPECT_LE(run.worst_excess, kTol) << "the reference passed the bound";
  EXPECT_LE(run.worst_acceleration, kAmax + kTol);
  EXPECT_LE(run.worst_speed, kVmax + kTol);
  EXPECT_EQ(run.dips, 0) << "stop-go pulses";
  EXPECT_GT(run.slowest_late, 0.5 * rate) << "rad/s: it stopped behind the bound";
  // It keeps up: behind the bound by the follow zone (0.08^2 / 2 + 0.08 * 0.15 = 0.015 rad)
  // plus what the bound gained while the door slowed from 0.6 rad/s to its pace (< 0.05 rad).
  EXPECT_LT(run.last_bound - run.last.position, 0.065);
  EXPECT_NEAR(run.last.velocity, rate, 0.2 * rate);
}

// The person stops: the bound stands still, and the door comes to rest on it at the limit.
TEST(MovingBound, WhenTheBoundStopsTheDoorComesToRestOnIt) {
  const FollowRun run = Follow(0.42, 0.08, 6.0, /*until=*/3.0);
  EXPECT_LE(run.worst_excess, kTol);
  EXPECT_LE(run.worst_acceleration, kAmax + kTol);
  EXPECT_EQ(run.last.velocity, 0.0);
  EXPECT_NEAR(run.last.position, run.last_bound, 1e-9) << "at rest on the bound";
}

// A faster obstacle (0.3 m/s, ~0.25 rad/s) and one barely moving (2 mrad per 100 ms, at the
// replan tolerance): the same, within the limits and without stop-go.
TEST(MovingBound, FastAndCreepingBoundsAreFollowedToo) {
  for (const double rate : {0.25, 0.02}) {
    const FollowRun run = Follow(0.42, rate, 3.0);
    EXPECT_LE(run.worst_excess, kTol) << rate;
    EXPECT_LE(run.worst_acceleration, kAmax + kTol) << rate;
    EXPECT_EQ(run.dips, 0) << rate;
  }
}

// A person walking towards the door: phi_obs shrinks by 10 mrad every 100 ms while the door
// opens towards it at 0.6 rad/s. Planned to each value as it is, the door rode the braking
// curve of a bound that then came 10 mrad closer and had to brake ever harder, passing it.
// Anticipated (rest where the bound will be then), it brakes once, within the limit, and
// rests short of the bound as the bound is when the door stands.
TEST(MovingBound, AnApproachingBoundIsAnticipatedAndNeverPassed) {
  const TrajectoryPlanner planner({.max_velocity = kVmax, .max_acceleration = kAmax});
  BoundRateEstimator estimator;
  const double rate = -0.1;
  for (double t = -0.5; t < 0.0; t += kDt) estimator.Update(t, Bound(t, 0.95, rate));
  Trajectory traj = Trajectory::Hold({0.05, 0.0}, 0.0);
  double planned_for = std::nan("");
  double peak_speed = 0.0;
  double previous_speed = 0.0;
  bool braking = false;
  for (double t = 0.0; t < 3.0; t += kDt) {
    const double bound = Bound(t, 0.95, rate);
    estimator.Update(t, bound);
    if (!(bound == planned_for)) {
      const ReferenceState at = traj.Sample(t);
      traj = planner
                 .Plan({.from = {at.position, at.velocity},
                        .start_time = t,
                        .goal_position = 1.2,
                        .upper_bound = bound,
                        .bound_rate = estimator.rate(),
                        .bound_refresh = 1.5 * estimator.refresh_interval(),
                        .from_acceleration = at.acceleration})
                 .trajectory;
      planned_for = bound;
    }
    const ReferenceState r = traj.Sample(t);
    if (r.velocity <= 0.0 && peak_speed > 0.0) {
      // At rest: it stays there until the bound reaches it (what then is not this test's).
      EXPECT_LE(r.position, bound + kTol) << "t " << t;
      if (r.position >= bound - 0.005) break;
      continue;
    }
    ASSERT_LE(r.position, bound + kTol) << "t " << t;
    ASSERT_LE(std::abs(r.acceleration), kAmax + kTol) << "t " << t;
    if (r.velocity < previous_speed - kTol) braking = true;
    if (braking) {
      ASSERT_LE(r.velocity, previous_speed + kTol) << "sped up again at t " << t;
    }
    previous_speed = r.velocity;
    peak_speed = std::max(peak_speed, r.velocity);
  }
  EXPECT_GT(peak_speed, 0.5) << "the door did open towards the obstacle";
}

// The bound comes closer than the comfortable braking distance: PlanBrake brakes at once with
// the gentlest deceleration that rests on it; a time-optimal plan with the stop deceleration
// would first have sped up towards it.
TEST(MovingBound, BrakingForABoundTooCloseNeverSpeedsUp) {
  const TrajectoryPlanner braking({.max_velocity = kVmax, .max_acceleration = 3.0});
  // 0.1 rad ahead at 0.5 rad/s: 1.25 rad/s^2 needed, more than 1, less than 3.
  const PlanResult r =
      braking.PlanBrake({.from = {0.6, 0.5}, .goal_position = 1.2, .upper_bound = 0.7});
  EXPECT_TRUE(r.bound_honoured);
  EXPECT_NEAR(r.trajectory.Sample(0.0).acceleration, -1.25, 1e-9);
  EXPECT_NEAR(r.trajectory.end_state().position, 0.7, 1e-12);
  EXPECT_EQ(r.trajectory.end_state().velocity, 0.0);
  // Even 3 rad/s^2 is too little 0.02 rad ahead: brake at it, pass the bound, come back.
  const PlanResult late =
      braking.PlanBrake({.from = {0.68, 0.5}, .goal_position = 1.2, .upper_bound = 0.7});
  EXPECT_FALSE(late.bound_honoured);
  EXPECT_NEAR(late.trajectory.Sample(0.0).acceleration, -3.0, 1e-9);
  EXPECT_NEAR(late.bound_overshoot, 0.25 / 6.0 - 0.02, 1e-9);
  EXPECT_NEAR(late.trajectory.end_state().position, 0.7, 1e-12);
}

// An opening never turns back: a person who walks up to the resting door moves phi_obs behind
// it, and the plan holds the door where it is; the same bound on a plan that may go both ways
// (e.g. a hold commanded by the user) brings it back to the bound.
TEST(MovingBound, AnOpeningHoldsWhenTheBoundFallsBehindTheDoor) {
  const TrajectoryPlanner planner({.max_velocity = kVmax, .max_acceleration = kAmax});
  const PlanRequest behind{.from = {0.6, 0.0}, .goal_position = 1.2, .upper_bound = 0.5};
  PlanRequest opening = behind;
  opening.forward_only = true;
  const Trajectory held = planner.Plan(opening).trajectory;
  for (double t = 0.0; t < 2.0; t += 0.01) {
    EXPECT_EQ(held.Sample(t).position, 0.6) << "t " << t;
  }
  EXPECT_NEAR(planner.Plan(behind).trajectory.end_state().position, 0.5, 1e-12);
}

// Braking too late for the bound at the stop limit: an opening comes to rest beyond it and
// stays; it does not come back towards closed.
TEST(MovingBound, AnOpeningThatBrakesPastTheBoundRestsThere) {
  const TrajectoryPlanner braking({.max_velocity = kVmax, .max_acceleration = 3.0});
  PlanRequest late{.from = {0.68, 0.5}, .goal_position = 1.2, .upper_bound = 0.7};
  late.forward_only = true;
  const PlanResult r = braking.PlanBrake(late);
  EXPECT_NEAR(r.trajectory.end_state().position, 0.68 + 0.25 / 6.0, 1e-9);
  EXPECT_EQ(r.trajectory.end_state().velocity, 0.0);
  double previous = 0.0;
  for (double t = 0.0; t < r.trajectory.end_time() + 0.5; t += 0.001) {
    const double position = r.trajectory.Sample(t).position;
    EXPECT_GE(position, previous - 1e-12) << "turned back at t " << t;
    previous = position;
  }
}

TEST(BoundRateEstimator, RateOfABoundRenewedInQuantisedSteps) {
  BoundRateEstimator e;
  for (double t = 0.0; t < 2.0; t += kDt) e.Update(t, Bound(t, 0.42, 0.08));
  // Over the 0.5 s window the 2 mrad rounding makes at most 4 mrad/0.4 s = 10 mrad/s.
  EXPECT_NEAR(e.rate(), 0.08, 0.01);
  EXPECT_NEAR(e.refresh_interval(), kRefresh, 0.01);
}

TEST(BoundRateEstimator, StandingBoundFewStepsAndNoObstacleHaveNoRate) {
  BoundRateEstimator e;
  for (double t = 0.0; t < 1.0; t += kDt) e.Update(t, 0.7);
  EXPECT_EQ(e.rate(), 0.0) << "standing";
  e.Update(1.0, 0.71);
  e.Update(1.1, 0.72);
  EXPECT_EQ(e.rate(), 0.0) << "two steps are one step's quantisation";
  e.Update(1.2, 0.73);
  EXPECT_NEAR(e.rate(), 0.1, 1e-9);
  for (double t = 1.2; t < 1.75; t += kDt) e.Update(t, 0.73);
  EXPECT_EQ(e.rate(), 0.0) << "no step for longer than the window: it stopped";
  e.Update(1.8, 0.75);
  e.Update(1.9, 0.77);
  e.Update(2.0, 0.79);
  EXPECT_NEAR(e.rate(), 0.2, 1e-9);
  e.Update(2.1, std::numeric_limits<double>::infinity());
  EXPECT_EQ(e.rate(), 0.0) << "no obstacle";
  e.Update(2.2, 0.5);
  e.Update(2.3, 0.52);
  EXPECT_EQ(e.rate(), 0.0) << "the history went with the obstacle";
}

}  // namespace
}  // namespace activedoor::motion_control
