// Planner + control law against the simulator's detailed door (detent, ventilation, packing,
// stick/slip friction the law does not know) at 1 kHz: the automatic motion, the obstacle
// bound, replanning, the emergency stop and the tracking-error monitor, each checked against
// the figure the model predicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "activedoor/motion_control/emergency_stop.h"
#include "activedoor/motion_control/motion_controller.h"
#include "activedoor/motion_control/tracking_error_monitor.h"
#include "activedoor/motion_control/trajectory_planner.h"
#include "simulated_door.h"

namespace activedoor::motion_control {
namespace {

using testing::SimulatedDoor;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInertia = 14.38;  // [kg m^2]

struct RunResult {
  double max_angle = -1e9;
  double min_angle = 1e9;
  double max_abs_error = 0.0;
  bool tripped = false;
  double trip_time = -1.0;
};

// Tracks `trajectory` until `until` [s]; `obstacle` (if > 0) is a stiff wall at that angle.
RunResult Track(SimulatedDoor& door, const Trajectory& trajectory, double until,
                double wall = -1.0) {
  const MotionController controller;
  TrackingErrorMonitor monitor;
  RunResult r;
  while (door.time < until) {
    const ReferenceState ref = trajectory.Sample(door.time);
    const DoorFeedback fb = door.Feedback();
    const ControlTorque out = controller.Compute(ref, fb);
    if (!r.tripped && monitor.Update(out.position_error, door.time)) {
      r.tripped = true;
      r.trip_time = door.time;
    }
    double wall_torque = 0.0;
    if (wall > 0.0 && fb.position > wall) {
      wall_torque = -2e4 * (fb.position - wall) - 400.0 * std::max(0.0, fb.velocity);
    }
    door.Step(r.tripped ? 0.0 : out.torque, wall_torque);
    r.max_angle = std::max(r.max_angle, door.plant.state().angle);
    r.min_angle = std::min(r.min_angle, door.plant.state().angle);
    r.max_abs_error = std::max(r.max_abs_error, std::abs(out.position_error));
  }
  return r;
}

TEST(ClosedLoop, AutoOpenFrom035To1RadStopsWithLessThanHalfADegreeOvershoot) {
  SimulatedDoor door(0.35);
  const TrajectoryPlanner planner;
  const PlanResult plan = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0});
  const RunResult r = Track(door, plan.trajectory, plan.trajectory.end_time() + 2.0);
  EXPECT_LT(r.max_angle, 1.0 + 0.5 * kDeg);
  EXPECT_NEAR(door.plant.state().angle, 1.0, 0.5 * kDeg) << "settles on the goal";
  EXPECT_NEAR(door.plant.state().velocity, 0.0, 1e-3);
  EXPECT_GE(r.min_angle, 0.35 - 0.5 * kDeg);
  EXPECT_FALSE(r.tripped) << "the clean run never trips the monitor";
  EXPECT_LT(r.max_abs_error, 0.01)
      << "detent 14 N m / (J Kp) = 4.3 mrad, plus the acceleration steps";
}

TEST(ClosedLoop, AutoCloseFrom1To035StopsWithLessThanHalfADegreeOvershoot) {
  SimulatedDoor door(1.0);
  const TrajectoryPlanner planner;
  const PlanResult plan = planner.Plan({.from = {1.0, 0.0}, .goal_position = 0.35});
  const RunResult r = Track(door, plan.trajectory, plan.trajectory.end_time() + 2.0);
  EXPECT_GT(r.min_angle, 0.35 - 0.5 * kDeg);
  EXPECT_NEAR(door.plant.state().angle, 0.35, 0.5 * kDeg);
  EXPECT_FALSE(r.tripped);
}

TEST(ClosedLoop, ObstacleAt08StopsTheDoorBelowIt) {
  SimulatedDoor door(0.35);
  const TrajectoryPlanner planner;
  const double phi_obs = 0.8;
  const double margin = 0.01;
  const PlanResult plan =
      planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.2, .upper_bound = phi_obs - margin});
  EXPECT_TRUE(plan.goal_limited);
  const RunResult r = Track(door, plan.trajectory, plan.trajectory.end_time() + 2.0);
  EXPECT_LT(r.max_angle, phi_obs);
  EXPECT_NEAR(door.plant.state().angle, phi_obs - margin, 0.5 * kDeg);
  EXPECT_FALSE(r.tripped);
}

TEST(ClosedLoop, ReplanningMidMotionKeepsTheReferenceContinuousAndTheDoorFollows) {
  SimulatedDoor door(0.35);
  const TrajectoryPlanner planner;
  const MotionController controller;
  TrackingErrorMonitor monitor;
  Trajectory traj = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.1}).trajectory;
  ReferenceState previous = traj.Sample(0.0);
  double max_angle = 0.0;
  // phi_obs appears (bound 0.90) after 0.6 s and moves closer (bound 0.82) after 0.75 s, when
  // the reference is at 0.62 rad with 0.6 rad/s: 0.18 rad braking distance, still reachable.
  bool first = false;
  bool second = false;
  while (door.time < 4.0) {
    if (!first && door.time >= 0.6) {
      first = true;
      const ReferenceState now = traj.Sample(door.time);
      const PlanResult p = planner.Plan({.from = {now.position, now.velocity},
                                         .start_time = door.time,
                                         .goal_position = 1.1,
                                         .upper_bound = 0.90});
      EXPECT_TRUE(p.bound_honoured);
      traj = p.trajectory;
    }
    if (!second && door.time >= 0.75) {
      second = true;
      const ReferenceState now = traj.Sample(door.time);
      const PlanResult p = planner.Plan({.from = {now.position, now.velocity},
                                         .start_time = door.time,
                                         .goal_position = 1.1,
                                         .upper_bound = 0.82});
      EXPECT_TRUE(p.bound_honoured) << "braking distance " << planner.BrakingDistance(now.velocity)
                                    << " from " << now.position;
      traj = p.trajectory;
    }
    const ReferenceState ref = traj.Sample(door.time);
    EXPECT_LE(std::abs(ref.position - previous.position), 0.6 * 1e-3 + 1e-9) << door.time;
    EXPECT_LE(std::abs(ref.velocity - previous.velocity), 1.0 * 1e-3 + 1e-9) << door.time;
    previous = ref;
    const ControlTorque out = controller.Compute(ref, door.Feedback());
    EXPECT_FALSE(monitor.Update(out.position_error, door.time));
    door.Step(out.torque);
    max_angle = std::max(max_angle, door.plant.state().angle);
  }
  EXPECT_LT(max_angle, 0.82 + 0.5 * kDeg);
  EXPECT_NEAR(door.plant.state().angle, 0.82, 0.5 * kDeg);
}

TEST(ClosedLoop, EmergencyStopOfADoorClosingAt06RadPerSecondWithinTheBrakingDistance) {
  // Bang-bang at tau_max decelerates at least tau_max / J (friction and the detent around
  // 0.55-0.6 rad only help): distance <= v^2 / (2 tau_max / J), plus one control period of
  // latency at full speed.
  const double v0 = 0.6;
  const double tau_max = 50.0;
  SimulatedDoor door(0.6, -v0);
  EmergencyStop stop({.torque_limit = tau_max, .standstill_speed = 0.02});
  const double analytic = v0 * v0 / (2.0 * tau_max / kInertia);
  bool braked = false;
  while (door.time < 1.0) {
    const EmergencyCommand cmd = stop.Update(door.Feedback().velocity);
    door.drive().set_brake(cmd.brake);
    braked = braked || cmd.brake;
    door.Step(cmd.torque);
  }
  const double travelled = 0.6 - door.plant.state().angle;
  EXPECT_TRUE(braked);
  EXPECT_EQ(door.plant.state().velocity, 0.0) << "held by the brake";
  EXPECT_GT(travelled, 0.5 * analytic) << "a real stop, not a jump";
  EXPECT_LE(travelled, analytic + v0 * 1e-3 + 1e-3);
}

TEST(ClosedLoop, EmergencyStopAnywhereWithinTheWorstCaseBrakingDistance) {
  // Elsewhere the detent (closing branch down to -10 N m) and gravity (the tilted hinge, up
  // to ~4.5 N m closing on a level car) push a closing door on; only the torque limit minus
  // those is sure to decelerate it.
  const sim::SwingDoorParams params = testing::LoadDoorParams();
  const double detent_push =
      -*std::min_element(params.detent.torque_closing.begin(), params.detent.torque_closing.end());
  const door_model::SwingDoorModel model;
  double gravity_push = 0.0;
  for (double phi = 0.0; phi <= 1.2; phi += 0.01) {
    gravity_push = std::max(gravity_push, -model.GravityTorque(phi, {}));
  }
  const double v0 = 0.6;
  const double tau_max = 50.0;
  const double a_worst = (tau_max - detent_push - gravity_push) / kInertia;
  for (const double start : {0.3, 0.45, 0.6, 0.85, 1.1}) {
    SimulatedDoor door(start, -v0);
    EmergencyStop stop({.torque_limit = tau_max, .standstill_speed = 0.02});
    while (door.time < 1.0) {
      const EmergencyCommand cmd = stop.Update(door.Feedback().velocity);
      door.drive().set_brake(cmd.brake);
      door.Step(cmd.torque);
    }
    const double travelled = start - door.plant.state().angle;
    EXPECT_LE(travelled, v0 * v0 / (2.0 * a_worst) + v0 * 1e-3 + 1e-3) << "from " << start;
    EXPECT_EQ(door.plant.state().velocity, 0.0) << "from " << start;
  }
}

TEST(ClosedLoop, BlockedDoorTripsTheTrackingMonitorAfterTheConfiguredTime) {
  SimulatedDoor door(0.35);
  const TrajectoryPlanner planner;
  const PlanResult plan = planner.Plan({.from = {0.35, 0.0}, .goal_position = 1.0});
  const double wall = 0.6;  // an obstacle the collision model did not see
  const RunResult r = Track(door, plan.trajectory, 3.0, wall);
  ASSERT_TRUE(r.tripped);
  // The reference passes wall + threshold at t_cross; the monitor trips 0.1 s later (plus
  // the small penetration of the wall and the lag of the door).
  double t_cross = 0.0;
  while (plan.trajectory.Sample(t_cross).position < wall + 0.05) t_cross += 1e-3;
  EXPECT_GT(r.trip_time, t_cross + 0.1 - 0.02);
  EXPECT_LT(r.trip_time, t_cross + 0.1 + 0.05);
  EXPECT_LT(r.max_angle, wall + 0.02) << "pressed into the wall by at most the torque limit";
}

TEST(ClosedLoop, LatchApproachBringsTheDoorIntoTheLockAtTheClosingSpeed) {
  // The plant's lock here catches at the pre-latch inside the seal (0.012 rad, seal contact at
  // 0.015 rad); the controller aims at the same angle.
  sim::SwingDoorParams params = testing::LoadDoorParams();
  params.latch.angle = 0.012;
  SimulatedDoor door(0.5, 0.0, params);
  const TrajectoryPlanner planner;
  const double closing_speed = 0.15;
  const PlanResult plan = planner.PlanLatchApproach(
      {.from = {0.5, 0.0}, .goal_position = params.latch.angle}, closing_speed);
  const MotionController controller;
  double latch_speed = 0.0;
  while (door.time < plan.trajectory.end_time() + 1.0 && !door.plant.state().latched) {
    const ControlTorque out =
        controller.Compute(plan.trajectory.Sample(door.time), door.Feedback());
    latch_speed = door.plant.state().velocity;
    door.Step(out.torque);
  }
  ASSERT_TRUE(door.plant.state().latched);
  EXPECT_NEAR(latch_speed, -closing_speed, 0.05);
}

}  // namespace
}  // namespace activedoor::motion_control
