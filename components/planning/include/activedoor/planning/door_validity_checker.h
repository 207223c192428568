// OMPL's state validity check for a two-DOF door: a state is valid when it keeps the joint
// limits and every link box is at least the safety margin away from every obstacle (exactly
// the clearance >= margin that DoorMotionValidator's walk uses, so the two never disagree). Const
// and thread-safe (it holds the immutable links and scene and an atomic counter only), so the
// portfolio's planners share one checker's data while each runs in its own thread.
//
// The safety margin doubles as the motion check's certificate: DoorValidityChecker::Resolution
// gives the joint-space step at which no link point moves more than the margin between two
// checked states, so a checked motion keeps a clearance of at least half the margin between them.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "activedoor/planning/door_links.h"
#include "activedoor/planning/obstacle_scene.h"

namespace activedoor::planning {

class DoorValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  DoorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                      std::shared_ptr<const DoorLinks> links,
                      std::shared_ptr<const ObstacleScene> scene, double safety_margin);

  bool isValid(const ompl::base::State* state) const override;
  // [m] Distance of the links (not grown) to the nearest obstacle.
  double clearance(const ompl::base::State* state) const override;

  // The same checks on a joint vector; Why says what makes it invalid (empty when valid).
  bool IsValid(const Eigen::Vector2d& q) const;
  double Clearance(const Eigen::Vector2d& q) const;
  std::string Why(const Eigen::Vector2d& q) const;

  // Validity and clearance evaluations so far (the motion walk's included).
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

  // [joint-space distance] The motion check's longest step: no link point moves farther than
  // `safety_margin` over it (DoorLinks::lipschitz), so every state between two checked ones is
  // within half the margin of one of them and keeps a clearance of at least margin / 2.
  static double Resolution(const DoorLinks& links, double safety_margin);

 private:
  std::shared_ptr<const DoorLinks> links_;
  std::shared_ptr<const ObstacleScene> scene_;
  double margin_;
  mutable std::atomic<std::uint64_t> checks_{0};
};

Eigen::Vector2d ToJoints(const ompl::base::State* state);

}  // namespace activedoor::planning
