// The planner's plans against the closed-form time-optimal profiles, the limits, the bound
// phi_obs - margin, and continuity of the reference across replans.
#include "activedoor/motion_control/trajectory_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace activedoor::motion_control {
namespace {

constexpr double kVmax = 0.6;  // [rad/s] the automatic speed limit
constexpr double kAmax = 1.0;  // [rad/s^2]
constexpr double kTol = 1e-9;

// Samples the trajectory every 0.5 ms and checks the limits and that position is the integral
// of velocity (i.e. continuous, no jumps between pieces).
void ExpectWithinLimitsAndContinuous(const Trajectory& t, double v_max = kVmax,
                                     double a_max = kAmax) {
  const double dt = 5e-4;
  ReferenceState prev = t.Sample(t.start_time());
  for (double time = t.start_time() + dt; time <= t.end_time() + 0.1; time += dt) {
    const ReferenceState s = t.Sample(time);
    EXPECT_LE(std::abs(s.acceleration), a_max + kTol) << "t " << time;
    // Only the start may be faster than the limit (it is brought down to it).
    if (std::abs(t.start_state().velocity) <= v_max) {
      EXPECT_LE(std::abs(s.velocity), v_max + kTol) << "t " << time;
    }
    EXPECT_NEAR(s.position - prev.position, 0.5 * (s.velocity + prev.velocity) * dt, 1e-6)
        << "position jumps at t " << time;
    EXPECT_NEAR(s.velocity - prev.velocity, 0.0, a_max * dt + kTol)
        << "velocity jumps at t " << time;
    prev = s;
  }
}

TEST(TrajectoryPlanner, RestToRestIsTheTrapezoidOfTheLimits) {
  const TrajectoryPlanner planner;
  const PlanResult r = planner.Plan({.from = {0.35, 0.0}, .start_time = 2.0, .goal_position = 1.0});
  ASSERT_TRUE(r.bound_honoured);
  EXPECT_FALSE(r.goal_limited);
  // 0.18 rad to reach 0.6 rad/s, 0.18 rad to stop, the rest 0.29 rad cruising.
  const double cruise = (0.65 - kVmax * kVmax / kAmax) / kVmax;
  EXPECT_NEAR(r.trajectory.duration(), 2.0 * kVmax / kAmax + cruise, 1e-9);
  EXPECT_NEAR(r.trajectory.Sample(2.0 + 0.3).acceleration, kAmax, kTol);
  EXPECT_NEAR(r.trajectory.Sample(2.0 + 1.0).velocity, kVmax, kTol);
  const ReferenceState end = r.trajectory.Sample(r.trajectory.end_time());
  EXPECT_NEAR(end.position, 1.0, 1e-12);
  EXPECT_EQ(end.velocity, 0.0);
  EXPECT_NEAR(r.trajectory.Sample(100.0).position, 1.0, 1e-12) << "holds the goal";
  EXPECT_NEAR(r.trajectory.max_position(), 1.0, 1e-12) << "no overshoot in the reference";
  ExpectWithinLimitsAndContinuous(r.trajectory);
}

TEST(TrajectoryPlanner, ShortMoveIsATriangleBelowTheSpeedLimit) {
  const TrajectoryPlanner planner;
  const PlanResult r = planner.Plan({.from = {0.5, 0.0}, .goal_position = 0.4});
  EXPECT_NEAR(r.trajectory.duration(), 2.0 * std::sqrt(0.1 / kAmax), 1e-9);
  EXPECT_NEAR(r.trajectory.Sample(std::sqrt(0.1 / kAmax)).velocity, -std::sqrt(0.1 * kAmax), 1e-9);
  EXPECT_NEAR(r.trajectory.end_state().position, 0.4, 1e-12);
  ExpectWithinLimitsAndContinuous(r.trajectory);
}

TEST(TrajectoryPlanner, StartFasterThanTheLimitIsBroughtDownToItAtTheLimit) {
  const TrajectoryPlanner planner({.max_velocity = 0.3, .max_acceleration = kAmax});
  const PlanResult r = planner.Plan({.from = {0.2, 0.6}, .goal_position = 1.0});
  EXPECT_NEAR(r.trajectory.Sample(0.1).acceleration, -kAmax, kTol);
  EXPECT_NEAR(r.trajectory.Sample(0.3 + 0.1).velocity, 0.3, kTol);
  EXPECT_NEAR(r.trajectory.end_state().position, 1.0, 1e-12);
  EXPECT_EQ(r.trajectory.end_state().velocity, 0.0);
  ExpectWithinLimitsAndContinuous(r.trajectory, 0.3);
}

TEST(TrajectoryPlanner, GoalBeyondTheObstacleBoundStopsOnTheBound) {
  const TrajectoryPlanner planner;
  const PlanResult r =
      planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0, .upper_bound = 0.78});
  EXPECT_TRUE(r.goal_limited);
  EXPECT_TRUE(r.bound_honoured);
  EXPECT_NEAR(r.trajectory.end_state().position, 0.78, 1e-12);
  EXPECT_LE(r.trajectory.max_position(), 0.78 + 1e-12);
}

TEST(TrajectoryPlanner, BoundCloserThanTheBrakingDistanceDeceleratesAtTheLimitAndSaysSo) {
  const TrajectoryPlanner planner;
  // At 0.6 rad/s the door needs 0.18 rad to stop; the bound is 0.05 rad ahead.
  const PlanResult r =
      planner.Plan({.from = {0.70, 0.6}, .goal_position = 1.0, .upper_bound = 0.75});
  EXPECT_FALSE(r.bound_honoured);
  EXPECT_NEAR(r.bound_overshoot, 0.70 + 0.18 - 0.75, 1e-9);
  EXPECT_NEAR(r.trajectory.max_position(), 0.88, 1e-9);
  for (double t : {0.0, 0.3, 0.59}) {
    EXPECT_NEAR(r.trajectory.Sample(t).acceleration, -kAmax, kTol) << "brakes at once, t " << t;
  }
  EXPECT_NEAR(r.trajectory.end_state().position, 0.75, 1e-12) << "and comes back to the bound";
  ExpectWithinLimitsAndContinuous(r.trajectory);
}

TEST(TrajectoryPlanner, StartBeyondTheBoundIsHonouredWhenThePlanGoesNoFurther) {
  const TrajectoryPlanner planner;
  // An obstacle appeared below the door: closing away from it is fine, opening on is not.
  const PlanResult closing =
      planner.Plan({.from = {0.8, 0.0}, .goal_position = 0.3, .upper_bound = 0.7});
  EXPECT_TRUE(closing.bound_honoured);
  EXPECT_NEAR(closing.bound_overshoot, 0.1, 1e-12);
  const PlanResult opening =
      planner.Plan({.from = {0.8, 0.2}, .goal_position = 1.0, .upper_bound = 0.7});
  EXPECT_FALSE(opening.bound_honoured);
  EXPECT_NEAR(opening.bound_overshoot, 0.1 + 0.02, 1e-9) << "0.2^2 / 2 further on";
  EXPECT_NEAR(opening.trajectory.end_state().position, 0.7, 1e-12) << "back to the bound";
}

TEST(TrajectoryPlanner, ReplanningMidMotionKeepsPositionAndVelocityContinuous) {
  const TrajectoryPlanner planner;
  const PlanResult first = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0});
  for (const double new_goal : {1.1, 0.9, 0.75, 0.5, 0.2}) {
    const double t_replan = 0.8;  // cruising at 0.6 rad/s
    const ReferenceState at = first.trajectory.Sample(t_replan);
    const PlanResult second = planner.Plan(
        {.from = {at.position, at.velocity}, .start_time = t_replan, .goal_position = new_goal});
    for (const double eps : {0.0, 1e-6}) {
      const ReferenceState after = second.trajectory.Sample(t_replan + eps);
      EXPECT_NEAR(after.position, at.position, 1e-6) << "goal " << new_goal;
      EXPECT_NEAR(after.velocity, at.velocity, 1e-5) << "goal " << new_goal;
    }
    EXPECT_NEAR(second.trajectory.end_state().position, new_goal, 1e-12);
    ExpectWithinLimitsAndContinuous(second.trajectory);
  }
}

TEST(TrajectoryPlanner, StopTrajectoryStopsWithinTheAccelerationLimit) {
  const TrajectoryPlanner planner;
  for (const double v : {0.6, -0.45, 0.0}) {
    const Trajectory stop = planner.PlanStop({0.5, v}, 1.0);
    EXPECT_NEAR(stop.duration(), std::abs(v) / kAmax, 1e-12);
    EXPECT_NEAR(stop.end_state().position, 0.5 + planner.BrakingDistance(v), 1e-12);
    EXPECT_NEAR(planner.BrakingDistance(v), v * std::abs(v) / (2 * kAmax), 1e-15);
    EXPECT_EQ(stop.end_state().velocity, 0.0);
    EXPECT_EQ(stop.Sample(5.0).velocity, 0.0) << "then rests";
    ExpectWithinLimitsAndContinuous(stop);
  }
}

TEST(TrajectoryPlanner, LatchApproachReachesTheLatchWithTheClosingSpeedThenRests) {
  const TrajectoryPlanner planner;
  const double closing_speed = 0.15;
  const PlanResult r =
      planner.PlanLatchApproach({.from = {0.9, 0.0}, .goal_position = 0.0}, closing_speed);
  // Find the crossing of the latch angle.
  double t = 0.0;
  while (r.trajectory.Sample(t).position > 0.0) t += 1e-5;
  EXPECT_NEAR(r.trajectory.Sample(t).velocity, -closing_speed, 1e-4);
  EXPECT_NEAR(r.trajectory.end_state().position, -closing_speed * closing_speed / (2.0 * kAmax),
              1e-12);
  EXPECT_EQ(r.trajectory.end_state().velocity, 0.0);
  ExpectWithinLimitsAndContinuous(r.trajectory);
}

TEST(TrajectoryPlanner, SlowApproachSpeedsUpToTheClosingSpeedJustBeforeTheLatch) {
  const TrajectoryPlanner planner({.max_velocity = 0.3, .max_acceleration = kAmax});
  const double closing_speed = 0.5;
  const PlanResult r =
      planner.PlanLatchApproach({.from = {0.9, 0.0}, .goal_position = 0.0}, closing_speed);
  const double speed_up = (0.5 * 0.5 - 0.3 * 0.3) / (2.0 * kAmax);  // 0.08 rad
  double t = 0.0;
  for (; r.trajectory.Sample(t).position > 0.0; t += 1e-5) {
    const ReferenceState s = r.trajectory.Sample(t);
    if (s.position > speed_up + 1e-6) {
      ASSERT_LE(std::abs(s.velocity), 0.3 + kTol) << "slow until the speed-up, at " << s.position;
    }
  }
  EXPECT_NEAR(r.trajectory.Sample(t).velocity, -closing_speed, 1e-4);
  EXPECT_NEAR(r.trajectory.end_state().position, -closing_speed * closing_speed / (2.0 * kAmax),
              1e-12);
  EXPECT_EQ(r.trajectory.end_state().velocity, 0.0);
  ExpectWithinLimitsAndContinuous(r.trajectory, closing_speed);
}

TEST(TrajectoryPlanner, RandomStatesReachTheirGoalsWithinTheLimits) {
  const TrajectoryPlanner planner;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 1.2);
  std::uniform_real_distribution<double> vel(-0.9, 0.9);
  std::uniform_real_distribution<double> end_vel(-0.6, 0.6);
  for (int i = 0; i < 300; ++i) {
    const PlanRequest req{.from = {pos(rng), vel(rng)},
                          .start_time = 0.5,
                          .goal_position = pos(rng),
                          .goal_velocity = i % 2 ? end_vel(rng) : 0.0};
    const PlanResult r = planner.Plan(req);
    const Trajectory& t = r.trajectory;
    EXPECT_NEAR(t.end_state().position, req.goal_position, 1e-9) << "case " << i;
    EXPECT_NEAR(t.end_state().velocity, req.goal_velocity, 1e-9) << "case " << i;
    EXPECT_NEAR(t.Sample(0.5).position, req.from.position, 1e-12) << "case " << i;
    EXPECT_NEAR(t.Sample(0.5).velocity, req.from.velocity, 1e-12) << "case " << i;
    // No plan is slower than going to the speed limit and back plus covering the distance
    // at half of it, a loose upper bound on the time-optimal duration.
    const double bound = (std::abs(req.from.velocity) + 2.0 * kVmax) / kAmax +
                         std::abs(req.goal_position - req.from.position) / (0.5 * kVmax) +
                         2.0 * kVmax / kAmax;
    EXPECT_LE(t.duration(), bound) << "case " << i;
    ExpectWithinLimitsAndContinuous(t);
  }
}

TEST(TrajectoryPlanner, BadLimitsAreNamed) {
  EXPECT_EQ(ValidateLimits({}), "");
  EXPECT_NE(ValidateLimits({.max_velocity = 0.0}).find("max_velocity"), std::string::npos);
  EXPECT_NE(ValidateLimits({.max_acceleration = -1.0}).find("max_acceleration"), std::string::npos);
}

}  // namespace
}  // namespace activedoor::motion_control
