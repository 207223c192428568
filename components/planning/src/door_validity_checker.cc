#include "activedoor/planning/door_validity_checker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <sstream>

namespace activedoor::planning {

Eigen::Vector2d ToJoints(const ompl::base::State* state) {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

DoorValidityChecker::DoorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                         std::shared_ptr<const DoorLinks> links,
                                         std::shared_ptr<const ObstacleScene> scene,
                                         double safety_margin)
    : ompl::base::StateValidityChecker(si),
      links_(std::move(links)),
      scene_(std::move(scene)),
      margin_(safety_margin) {
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

bool DoorValidityChecker::IsValid(const Eigen::Vector2d& q) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  if (!links_->limits().Violation(q).empty()) return false;
  const DoorLinks::Boxes boxes = links_->At(q);
  for (int i = 0; i < links_->link_count(); ++i) {
    if (scene_->FirstWithin(boxes[static_cast<std::size_t>(i)], margin_) >= 0) return false;
  }
  return true;
}

double DoorValidityChecker::Clearance(const Eigen::Vector2d& q) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  const DoorLinks::Boxes boxes = links_->At(q);
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < links_->link_count(); ++i) {
    d = std::min(d, scene_->Distance(boxes[static_cast<std::size_t>(i)]));
  }
  return d;
}

std::string DoorValidityChecker::Why(const Eigen::Vector2d& q) const {
  std::string limit = links_->limits().Violation(q);
  if (!limit.empty()) return "outside the joint limits: " + limit;
  const DoorLinks::Boxes boxes = links_->At(q);
  for (int i = 0; i < links_->link_count(); ++i) {
    const int hit = scene_->FirstWithin(boxes[static_cast<std::size_t>(i)], margin_);
    if (hit >= 0) {
      std::ostringstream out;
      out << "the " << links_->link_name(i) << " comes within the safety margin of " << margin_
          << " m of obstacle " << hit << " (id "
          << scene_->obstacles()[static_cast<std::size_t>(hit)].id << ", clearance " << Clearance(q)
          << " m)";
      return out.str();
    }
  }
  return {};
}

bool DoorValidityChecker::isValid(const ompl::base::State* state) const {
  return IsValid(ToJoints(state));
}

double DoorValidityChecker::clearance(const ompl::base::State* state) const {
  return Clearance(ToJoints(state));
}

double DoorValidityChecker::Resolution(const DoorLinks& links, double safety_margin) {
  return safety_margin / links.lipschitz();
}

}  // namespace activedoor::planning
