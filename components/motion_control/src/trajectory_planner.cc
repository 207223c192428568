#include "activedoor/motion_control/trajectory_planner.h"

#include <algorithm>
#include <cmath>

namespace activedoor::motion_control {

namespace {
// [rad] a reference this close to the bound counts as on it (rounding of the pieces).
constexpr double kBoundTolerance = 1e-9;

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

void TrajectoryPlanner::AppendTransition(Trajectory& traj, double goal,
                                         double goal_velocity) const {
  const double a = limits_.max_acceleration;
  const double v_max = limits_.max_velocity;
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
  Trajectory traj = Trajectory::Hold(request.from, request.start_time);
  AppendTransition(traj, goal, goal_velocity);
  return Finish(traj, limited, request.upper_bound);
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
  AppendTransition(traj, latch + speed_up, -cruise);
  traj.Append((speed - cruise) / a, -a);
  traj.Append(speed / a, a);
  return Finish(traj, limited, request.upper_bound);
}

Trajectory TrajectoryPlanner::PlanStop(const MotionState& from, double start_time) const {
  Trajectory traj = Trajectory::Hold(from, start_time);
  traj.Append(std::abs(from.velocity) / limits_.max_acceleration,
              -Sign(from.velocity) * limits_.max_acceleration);
  return traj;
}

}  // namespace activedoor::motion_control
