#include "activedoor/motion_control/trajectory_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace activedoor::motion_control {

namespace {
// [rad] a reference this close to the bound counts as on it (rounding of the pieces).
constexpr double kBoundTolerance = 1e-9;
// [rad/s] a bound slower than this stands: the plan stops on it.
constexpr double kStandingBound = 1e-3;
// A door within this share of the follow speed counts as following.
constexpr double kFollowBand = 0.5;
// [rad/s] speeds this close are the same (no acceleration needed between them).
constexpr double kSameSpeed = 1e-9;
// Fixed-point steps for where an approaching bound will be when the door rests: the rest time
// changes by |rate| / v of the bound's shift per step, a few percent at pedestrian speeds.
constexpr int kAheadIterations = 4;

double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }
}  // namespace

std::string ValidateLimits(const TrajectoryLimits& limits) {
  if (!(limits.max_velocity > 0.0) || !std::isfinite(limits.max_velocity)) {
    return "max_velocity = " + std::to_string(limits.max_velocity) +
           " rad/s: must be positive and finite";
  }
  if (!(limits.max_acceleration > 0.0) || !std::isfinite(limits.max_acceleration)) {
    return "max_acceleration = " + std::to_string(limits.max_acceleration) +
           " rad/s^2: must be positive and finite";
  }
  return {};
}

TrajectoryPlanner::TrajectoryPlanner(const TrajectoryLimits& limits) : limits_(limits) {}

double TrajectoryPlanner::BrakingDistance(double velocity) const {
  return velocity * std::abs(velocity) / (2.0 * limits_.max_acceleration);
}

void TrajectoryPlanner::AppendTransition(Trajectory& traj, double goal, double goal_velocity,
                                         double v_max) const {
  const double a = limits_.max_acceleration;
  const MotionState from = traj.end_state();
  const double ve = std::clamp(goal_velocity, -v_max, v_max);
  const double dp = goal - from.position;
  const double v0 = from.velocity;

  // Displacement of going straight from v0 to ve at the limit; more distance than that means
  // the velocity has to rise above both first (sigma = +1), less means below (sigma = -1).
  const double direct = 0.5 * (v0 + ve) * std::abs(ve - v0) / a;
  const double sigma = dp >= direct ? 1.0 : -1.0;

  // Mirrored so that the velocity peaks upwards: u = sigma v, p = sigma dp >= sigma direct.
  const double p = sigma * dp;
  const double u0 = sigma * v0;
  const double ue = sigma * ve;
  const double peak = std::sqrt(std::max(0.0, a * p + 0.5 * (u0 * u0 + ue * ue)));
  if (peak <= v_max) {  // triangle (or a single ramp when the peak is one of the ends)
    traj.Append((peak - u0) / a, sigma * a);
    traj.Append((peak - ue) / a, -sigma * a);
    return;
  }
  // Trapezoid: to the speed limit (down to it when starting faster), cruise, down to ve.
  const double a1 = v_max >= u0 ? a : -a;
  const double d1 = (v_max * v_max - u0 * u0) / (2.0 * a1);
  const double d3 = (v_max * v_max - ue * ue) / (2.0 * a);
  traj.Append((v_max - u0) / a1, sigma * a1);
  traj.Append(std::max(0.0, (p - d1 - d3) / v_max), 0.0);
  traj.Append((v_max - ue) / a, -sigma * a);
}

PlanResult TrajectoryPlanner::Finish(Trajectory traj, bool goal_limited, double upper_bound) const {
  PlanResult result{.trajectory = traj, .goal_limited = goal_limited};
  result.bound_overshoot = std::max(0.0, traj.max_position() - upper_bound);
  // A start already beyond the bound is no fault of the plan, as long as it goes no further.
  const double allowed = std::max(upper_bound, traj.start_state().position);
  result.bound_honoured = traj.max_position() <= allowed + kBoundTolerance;
  return result;
}

PlanResult TrajectoryPlanner::Plan(const PlanRequest& request) const {
  double goal = request.goal_position;
  double goal_velocity = request.goal_velocity;
  bool limited = false;
  if (goal > request.upper_bound) {
    goal = request.upper_bound;
    limited = true;
  }
  if (goal >= request.upper_bound - kBoundTolerance && goal_velocity > 0.0) goal_velocity = 0.0;
  // An opening that rests where the bound fell behind it stays there. A reference still moving
  // on past its bound (a replan on the bound it is arriving at) is left to the transition.
  if (request.forward_only && goal < request.from.position &&
      std::abs(request.from.velocity) <= kStandingBound) {
    return Finish(Trajectory::Hold(request.from, request.start_time), limited, request.upper_bound);
  }
  if (limited && request.bound_rate > kStandingBound) return PlanFollow(request);
  if (request.bound_rate < -kStandingBound) {
    if (std::optional<PlanResult> r = PlanAhead(request)) return *r;
  }
  Trajectory traj = Trajectory::Hold(request.from, request.start_time);
  AppendTransition(traj, goal, goal_velocity, limits_.max_velocity);
  return Finish(traj, limited, request.upper_bound);
}

std::optional<PlanResult> TrajectoryPlanner::PlanAhead(const PlanRequest& request) const {
  const MotionState& from = request.from;
  const double stop_point = from.position + BrakingDistance(from.velocity);
  // Past stopping before the bound as it is: for Plan() (and PlanBrake) to sort out.
  if (stop_point > request.upper_bound) return std::nullopt;
  PlanRequest ahead = request;
  ahead.bound_rate = 0.0;
  double to_rest = 0.0;  // [s] from the start until the plan is at rest
  Trajectory traj;
  for (int i = 0; i < kAheadIterations; ++i) {
    ahead.upper_bound =
        request.upper_bound + request.bound_rate * (to_rest + request.bound_refresh);
    if (ahead.upper_bound >= request.goal_position) return std::nullopt;  // does not limit it
    if (stop_point >= ahead.upper_bound) {
      // Too late to rest short of where the bound will be: brake now at the limit, which
      // rests short of the bound as it is.
      return Finish(PlanStop(from, request.start_time), true, request.upper_bound);
    }
    traj = Plan(ahead).trajectory;
    to_rest = traj.end_time() - request.start_time;
  }
  return Finish(traj, true, request.upper_bound);
}

PlanResult TrajectoryPlanner::PlanFollow(const PlanRequest& request) const {
  const double a = limits_.max_acceleration;
  const double bound = request.upper_bound;
  const double vf = std::min(request.bound_rate, limits_.max_velocity);
  const double p = request.from.position;
  const double v = request.from.velocity;
  // The follow zone [entry, bound]: entered at vf, cruised through for one refresh of the
  // bound, braked at the limit to rest on the bound.
  const double braking = vf * vf / (2.0 * a);
  const double entry = bound - braking - vf * request.bound_refresh;
  Trajectory traj = Trajectory::Hold(request.from, request.start_time);
  const auto through_zone = [&] {
    traj.Append(vf > 0.0 ? (bound - braking - entry) / vf : 0.0, 0.0);
    traj.Append(vf / a, -a);
  };
  if (p < entry && v >= 0.0) {
    const double room = entry - p;
    // Close to the follow speed (and not speeding up at the limit through it, as a start
    // does), or slowing down towards it: the gentlest constant acceleration that meets the
    // entry at vf. A replan after the bound moved on thus never re-accelerates a door that is
    // braking, nor brakes one that cruises behind the bound.
    const bool speeding_up = request.from_acceleration >= a * (1.0 - kFollowBand);
    const bool near = std::abs(v - vf) <= kFollowBand * vf && !speeding_up;
    const bool slowing = v > vf && request.from_acceleration < 0.0;
    const double gentle = (vf * vf - v * v) / (2.0 * room);
    if ((near || slowing) && std::abs(gentle) <= a) {
      traj.Append(std::abs(vf - v) > kSameSpeed ? (vf - v) / gentle : room / vf, gentle);
      through_zone();
      return Finish(traj, true, bound);
    }
    // Far from it (a start, a catch-up at the speed limit): time-optimal to the entry, as long
    // as the entry can be met at vf without passing it.
    if (room >= 0.5 * std::abs(vf * vf - v * v) / a) {
      AppendTransition(traj, entry, vf, limits_.max_velocity);
      through_zone();
      return Finish(traj, true, bound);
    }
  }
  // In the zone, or too fast to meet its entry at vf: to rest on the bound, no faster than vf.
  AppendTransition(traj, bound, 0.0, vf);
  return Finish(traj, true, bound);
}

PlanResult TrajectoryPlanner::PlanLatchApproach(const PlanRequest& request,
                                                double closing_speed) const {
  const double a = limits_.max_acceleration;
  const double speed = std::abs(closing_speed);
  double latch = request.goal_position;
  bool limited = false;
  if (latch > request.upper_bound) {
    latch = request.upper_bound;
    limited = true;
  }
  Trajectory traj = Trajectory::Hold(request.from, request.start_time);
  const double cruise = std::min(speed, limits_.max_velocity);
  // Where the final speed-up from the cruise to the closing speed has to begin.
  const double speed_up = (speed * speed - cruise * cruise) / (2.0 * a);
  AppendTransition(traj, latch + speed_up, -cruise, limits_.max_velocity);
  traj.Append((speed - cruise) / a, -a);
  traj.Append(speed / a, a);
  return Finish(traj, limited, request.upper_bound);
}

PlanResult TrajectoryPlanner::PlanBrake(const PlanRequest& request) const {
  const double a = limits_.max_acceleration;
  const double bound = request.upper_bound;
  const double p = request.from.position;
  const double v = request.from.velocity;
  if (!(v > 0.0) || !std::isfinite(bound)) return Plan(request);
  Trajectory traj = Trajectory::Hold(request.from, request.start_time);
  const double rest = std::min(request.goal_position, bound);
  const double needed =
      p < rest ? v * v / (2.0 * (rest - p)) : std::numeric_limits<double>::infinity();
  if (needed <= a) {
    traj.Append(v / needed, -needed);
  } else {
    traj.Append(v / a, -a);
    // Back to the bound, unless an opening: that holds where it came to rest.
    if (!request.forward_only) AppendTransition(traj, rest, 0.0, limits_.max_velocity);
  }
  return Finish(traj, true, bound);
}

Trajectory TrajectoryPlanner::PlanStop(const MotionState& from, double start_time) const {
  Trajectory traj = Trajectory::Hold(from, start_time);
  traj.Append(std::abs(from.velocity) / limits_.max_acceleration,
              -Sign(from.velocity) * limits_.max_acceleration);
  return traj;
}

}  // namespace activedoor::motion_control
