#include "activedoor/planning/door_motion_validator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>

namespace activedoor::planning {

DoorMotionValidator::DoorMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                         std::shared_ptr<const DoorValidityChecker> checker,
                                         std::shared_ptr<const DoorLinks> links,
                                         double safety_margin)
    : ompl::base::MotionValidator(si),
      checker_(std::move(checker)),
      links_(std::move(links)),
      margin_(safety_margin) {}

double DoorMotionValidator::Walk(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double length = (b - a).norm();
  if (length == 0.0) return 1.0;
  const double lipschitz = links_->lipschitz();
  const double min_step = margin_ / lipschitz;
  // The clearance bound says nothing of the joint limits: a walk that leaves them stops there,
  // else a planner would take an interpolated state beyond a limit as the last valid one.
  const auto within_limits = [&](const Eigen::Vector2d& q) {
    return links_->limits().Violation(q).empty();
  };
  double s = 0.0;          // joint-space distance walked from a
  double certified = 0.0;  // up to here every state is certified
  while (true) {
    const Eigen::Vector2d q = a + (b - a) * (s / length);
    const double c = checker_->Clearance(q);
    if (!(c >= margin_) || !within_limits(q)) {
      ++invalid_;
      return certified / length;
    }
    certified = s;
    const double step = std::max((c - margin_) / lipschitz, min_step);
    if (s + step >= length) break;
    s += step;
  }
  if (!within_limits(b)) {  // the limits are convex: only the end can still be beyond them
    ++invalid_;
    return certified / length;
  }
  ++valid_;
  return 1.0;
}

bool DoorMotionValidator::checkMotion(const ompl::base::State* s1,
                                      const ompl::base::State* s2) const {
  if (!si_->isValid(s2)) {
    ++invalid_;
    return false;
  }
  // Always walked in one direction (from the lexicographically smaller end), so a motion and its
  // reverse get the same answer, as a path check after a planner's goal tree expects.
  Eigen::Vector2d a = ToJoints(s1);
  Eigen::Vector2d b = ToJoints(s2);
  if (std::lexicographical_compare(b.data(), b.data() + 2, a.data(), a.data() + 2)) std::swap(a, b);
  return Walk(a, b) >= 1.0;
}

bool DoorMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                      std::pair<ompl::base::State*, double>& last_valid) const {
  const Eigen::Vector2d a = ToJoints(s1);
  const Eigen::Vector2d b = ToJoints(s2);
  double fraction = Walk(a, b);
  if (fraction >= 1.0) {
    if (si_->isValid(s2)) return true;
    --valid_;
    ++invalid_;
    // The end state alone is invalid (its grown box touches): stop one discrete step short.
    const double length = (b - a).norm();
    fraction = std::max(0.0, 1.0 - (margin_ / links_->lipschitz()) / length);
  }
  last_valid.second = fraction;
  if (last_valid.first != nullptr) {
    si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
  }
  return false;
}

}  // namespace activedoor::planning
