#include "activedoor/planning/path_planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>

#include <cmath>
#include <sstream>

#include "activedoor/planning/door_motion_validator.h"
#include "activedoor/planning/door_validity_checker.h"

namespace activedoor::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

bool SameObstacle(const collision::Obstacle& a, const collision::Obstacle& b) {
  return a.id == b.id && a.shape == b.shape && a.position == b.position &&
         a.orientation.coeffs() == b.orientation.coeffs() && a.size == b.size;
}

std::string Joints(const Eigen::Vector2d& q) {
  std::ostringstream out;
  out << "(" << q(0) << ", " << q(1) << ")";
  return out.str();
}

}  // namespace

struct PathPlanner::Simplifier {
  explicit Simplifier(const ob::SpaceInformationPtr& si) : simplifier(si) {}
  og::PathSimplifier simplifier;
};

runtime::Status Validate(const PlanningParams& p) {
  if (!(p.safety_margin > 0.0) || !std::isfinite(p.safety_margin)) {
    return runtime::Error{"planning: safety_margin must be a finite length > 0 m"};
  }
  if (runtime::Status s = Validate(p.rates); !s.ok()) return s;
  return Validate(p.portfolio);
}

PlanningParams DefaultPlanningParams(sim::TwoDofDoorType type) {
  PlanningParams p;
  if (type == sim::TwoDofDoorType::kTwoLink) {
    p.rates.max_velocity = {1.0, 1.0};
    p.rates.max_acceleration = {2.0, 2.0};
  } else {
    p.rates.max_velocity = {0.5, 1.0};
    p.rates.max_acceleration = {1.0, 2.0};
  }
  return p;
}

double JointPathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

PathPlanner::~PathPlanner() = default;

runtime::Expected<std::unique_ptr<PathPlanner>> PathPlanner::Create(
    std::shared_ptr<const DoorLinks> links, const PlanningParams& params,
    std::vector<PlannerSpec> planners) {
  if (runtime::Status s = Validate(params); !s.ok()) return runtime::Error{s.message()};
  if (planners.empty()) return runtime::Error{"planning: the portfolio needs a planner"};
  std::unique_ptr<PathPlanner> p(new PathPlanner());
  p->links_ = std::move(links);
  p->params_ = params;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int j = 0; j < 2; ++j) {
    bounds.setLow(static_cast<unsigned>(j), p->links_->limits().lower(j));
    bounds.setHigh(static_cast<unsigned>(j), p->links_->limits().upper(j));
  }
  space->setBounds(bounds);
  p->space_ = space;
  const double resolution = DoorValidityChecker::Resolution(*p->links_, params.safety_margin);
  p->si_ = std::make_shared<ob::SpaceInformation>(p->space_);
  p->si_->setStateValidityCheckingResolution(resolution / p->space_->getMaximumExtent());
  p->portfolio_ = std::make_unique<PlannerPortfolio>(p->space_, std::move(planners),
                                                     params.portfolio, resolution);
  auto empty = ObstacleScene::Create({});
  p->Rebuild(std::make_shared<const ObstacleScene>(std::move(empty.value())));
  return p;
}

void PathPlanner::Rebuild(std::shared_ptr<const ObstacleScene> scene) {
  scene_ = std::move(scene);
  checker_ = std::make_shared<DoorValidityChecker>(si_, links_, scene_, params_.safety_margin);
  si_->setStateValidityChecker(checker_);
  si_->setMotionValidator(
      std::make_shared<DoorMotionValidator>(si_, checker_, links_, params_.safety_margin));
  si_->setup();
  simplifier_ = std::make_unique<Simplifier>(si_);
  portfolio_->SetValidity([this](const ob::SpaceInformationPtr& si) {
    auto checker = std::make_shared<DoorValidityChecker>(si, links_, scene_, params_.safety_margin);
    si->setStateValidityChecker(checker);
    si->setMotionValidator(
        std::make_shared<DoorMotionValidator>(si, checker, links_, params_.safety_margin));
  });
}

runtime::Status PathPlanner::SetObstacles(const std::vector<collision::Obstacle>& obstacles) {
  const std::vector<collision::Obstacle>& current = scene_->obstacles();
  if (current.size() == obstacles.size() &&
      std::equal(current.begin(), current.end(), obstacles.begin(), SameObstacle)) {
    return runtime::Status::Ok();
  }
  auto scene = ObstacleScene::Create(obstacles);
  if (!scene) return runtime::Error{scene.message()};
  Rebuild(std::make_shared<const ObstacleScene>(std::move(scene.value())));
  return runtime::Status::Ok();
}

runtime::Expected<PlanResult> PathPlanner::Plan(const PlanRequest& request) {
  if (!(request.plan_budget > 0.0) || !std::isfinite(request.plan_budget) ||
      !(request.simplify_budget >= 0.0) || !std::isfinite(request.simplify_budget)) {
    return runtime::Error{"planning: plan_budget must be > 0 s and simplify_budget >= 0 s"};
  }
  if (std::string why = checker_->Why(request.start); !why.empty()) {
    return runtime::Error{"planning: the start " + Joints(request.start) + " is invalid: " + why};
  }
  if (std::string why = checker_->Why(request.goal); !why.empty()) {
    return runtime::Error{"planning: the goal " + Joints(request.goal) + " is invalid: " + why};
  }
  auto raced = portfolio_->Solve(request.start, request.goal, request.plan_budget);
  if (!raced) return runtime::Error{raced.message()};
  PlanResult result;
  result.portfolio = std::move(raced.value());
  result.raw_path = result.portfolio.path;
  result.winner = portfolio_->specs()[static_cast<std::size_t>(result.portfolio.winner)].name;

  og::PathGeometric path(si_);
  for (const Eigen::Vector2d& q : result.raw_path) {
    ob::ScopedState<ob::RealVectorStateSpace> s(space_);
    s[0] = q(0);
    s[1] = q(1);
    path.append(s.get());
  }
  if (request.simplify_budget > 0.0) {
    simplifier_->simplifier.simplify(path, request.simplify_budget);
  }
  for (unsigned k = 0; k < path.getStateCount(); ++k) {
    result.path.push_back(ToJoints(path.getState(k)));
  }
  result.raw_length = JointPathLength(result.raw_path);
  result.length = JointPathLength(result.path);
  auto trajectory = JointTrajectory::Through(result.path, params_.rates);
  if (!trajectory) return runtime::Error{trajectory.message()};
  result.trajectory = std::move(trajectory.value());
  return result;
}

}  // namespace activedoor::planning
