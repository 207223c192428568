// OMPL's motion check for a door: a straight joint-space motion is valid when its end state is
// valid and a walk from its start certifies every state between. At each walked state q the
// clearance c(q) of the (not grown) links is computed; the walk advances by
//   max((c - m) / L, m / L)        (m: safety margin, L: DoorLinks::lipschitz)
// The first term keeps every state passed over at clearance >= m (no link point moves farther
// than L |dq|); the second, the fixed step of a discrete check, keeps them at >= m / 2 from the
// two walked states around them. A walked state with c < m ends the walk as invalid. Far from
// obstacles the walk takes long steps, near them the discrete check's: the same certificate as
// OMPL's DiscreteMotionValidator at the resolution DoorValidityChecker::Resolution, with fewer
// checks. The joint limits are convex, so a motion between two states inside them stays inside.
#pragma once

#include <ompl/base/MotionValidator.h>

#include <memory>

#include "activedoor/planning/door_validity_checker.h"

namespace activedoor::planning {

class DoorMotionValidator final : public ompl::base::MotionValidator {
 public:
  DoorMotionValidator(const ompl::base::SpaceInformationPtr& si,
                      std::shared_ptr<const DoorValidityChecker> checker,
                      std::shared_ptr<const DoorLinks> links, double safety_margin);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  // The fraction of the motion a to b that is certified (1 when all of it is).
  double Walk(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  std::shared_ptr<const DoorValidityChecker> checker_;
  std::shared_ptr<const DoorLinks> links_;
  double margin_;
};

}  // namespace activedoor::planning
