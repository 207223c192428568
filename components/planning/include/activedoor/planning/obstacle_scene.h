// The obstacle set as FCL shapes, queried with link boxes. Immutable after Create, so any number
// of threads may query one scene at once (the planners of the portfolio do): every query builds
// its FCL request and result on its own stack and FCL's shape routines keep no state.
//
// Each query first compares axis-aligned bounding boxes (a linear scan, a few ns per obstacle).
// Spheres against a link box have a closed form (the sphere's centre clamped into the box, ~20
// ns, where FCL's dispatch and solver cost ~1 us); boxes and cylinders go to FCL's narrow phase.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/collision/obstacle.h"
#include "activedoor/planning/door_links.h"
#include "activedoor/runtime/result.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace activedoor::planning {

class ObstacleScene {
 public:
  // Fails on a shape of zero or negative size or a non-finite pose, naming the obstacle.
  static runtime::Expected<ObstacleScene> Create(const std::vector<collision::Obstacle>& obstacles);

  std::size_t size() const { return entries_.size(); }
  const std::vector<collision::Obstacle>& obstacles() const { return obstacles_; }

  // Index of the first obstacle nearer to the box than `margin` [m] (touching for 0), or -1.
  int FirstWithin(const LinkBox& box, double margin) const;
  // [m] Distance from the box to the nearest obstacle; +inf without obstacles, <= 0 in contact.
  double Distance(const LinkBox& box) const;

 private:
  struct Entry {
    std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero();
    Eigen::Vector3d aabb_max = Eigen::Vector3d::Zero();
    double sphere_radius = 0.0;  // > 0: a sphere, checked in closed form
  };

  std::vector<collision::Obstacle> obstacles_;
  std::vector<Entry> entries_;
};

}  // namespace activedoor::planning
