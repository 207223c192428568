// Plans a two-DOF door's motion in joint space: validates the query, races the portfolio
// against the current obstacle set, simplifies the winner's path within a time budget
// (OMPL's PathSimplifier: vertex reduction, shortcuts, B-spline smoothing, each change
// checked), and time-parameterises it within the joint rate limits. Budgets come in with the
// request; the only clock read is OMPL's own, in its termination conditions.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/collision/obstacle.h"
#include "activedoor/planning/door_links.h"
#include "activedoor/planning/joint_trajectory.h"
#include "activedoor/planning/obstacle_scene.h"
#include "activedoor/planning/planner_portfolio.h"
#include "activedoor/runtime/result.h"

namespace activedoor::planning {

class DoorValidityChecker;

struct PlanningParams {
  // [m] Every checked state keeps each link this far from every obstacle; states between two
  // checks keep at least half of it (DoorValidityChecker::Resolution).
  double safety_margin = 0.01;
  JointRateLimits rates;
  PortfolioParams portfolio;
};
runtime::Status Validate(const PlanningParams& p);

// The defaults of a door type: TLD 1 rad/s, 2 rad/s^2 per joint; PSD slider 0.5 m/s, 1 m/s^2
// and door 1 rad/s, 2 rad/s^2 (assumptions of a comfortable automatic opening).
PlanningParams DefaultPlanningParams(sim::TwoDofDoorType type);

struct PlanRequest {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double plan_budget = 0.1;       // [s] for the portfolio
  double simplify_budget = 0.01;  // [s] for the simplifier (0: none)
};

struct PlanResult {
  std::vector<Eigen::Vector2d> raw_path;  // the winner's waypoints
  std::vector<Eigen::Vector2d> path;      // simplified
  double raw_length = 0.0;                // joint-space length
  double length = 0.0;
  std::string winner;
  PortfolioResult portfolio;
  JointTrajectory trajectory;
};

class PathPlanner {
 public:
  static runtime::Expected<std::unique_ptr<PathPlanner>> Create(
      std::shared_ptr<const DoorLinks> links, const PlanningParams& params,
      std::vector<PlannerSpec> planners = DefaultPlanners());
  ~PathPlanner();
  PathPlanner(const PathPlanner&) = delete;
  PathPlanner& operator=(const PathPlanner&) = delete;

  // Replaces the obstacle set. An equal set (same ids, shapes, poses and sizes) keeps the
  // planners' roadmaps; a different one clears them. Fails on a bad obstacle, keeping the old set.
  runtime::Status SetObstacles(const std::vector<collision::Obstacle>& obstacles);

  // Fails when the start or goal is outside the joint limits or too near an obstacle (saying
  // which and why), on bad budgets, or when no planner finds a path within the budget.
  runtime::Expected<PlanResult> Plan(const PlanRequest& request);

  const DoorValidityChecker& checker() const { return *checker_; }
  const PlannerPortfolio& portfolio() const { return *portfolio_; }

 private:
  PathPlanner() = default;
  void Rebuild(std::shared_ptr<const ObstacleScene> scene);

  std::shared_ptr<const DoorLinks> links_;
  PlanningParams params_;
  std::shared_ptr<ompl::base::StateSpace> space_;
  std::shared_ptr<ompl::base::SpaceInformation> si_;  // simplification and checks
  std::shared_ptr<DoorValidityChecker> checker_;
  std::shared_ptr<const ObstacleScene> scene_;
  std::unique_ptr<PlannerPortfolio> portfolio_;
  struct Simplifier;
  std::unique_ptr<Simplifier> simplifier_;
};

double JointPathLength(const std::vector<Eigen::Vector2d>& path);

}  // namespace activedoor::planning
