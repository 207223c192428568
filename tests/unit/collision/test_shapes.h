// Shapes with hand-computable answers for the collision tests.
#pragma once

#include <cmath>
#include <vector>

#include "activedoor/collision/door_hull.h"
#include "activedoor/collision/obstacle.h"

namespace activedoor::collision::test {

// A flat door of length `length` along x, height `height` along z, its outer skin at y = 0 and
// its inner skin at y = thickness (door frame), hinge axis = the z axis.
inline ConvexHull Plate(double length = 1.0, double height = 1.0, double thickness = 0.02) {
  std::vector<Eigen::Vector3d> p;
  for (double y : {0.0, thickness})
    for (double x : {0.0, length})
      for (double z : {0.0, height}) p.emplace_back(x, y, z);
  return ExtrudedHull(p).value();
}

inline Obstacle Box(std::uint32_t id, Eigen::Vector3d center, Eigen::Vector3d size,
                    double yaw = 0.0) {
  Obstacle o;
  o.id = id;
  o.shape = ObstacleShape::kBox;
  o.position = center;
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  o.size = size;
  return o;
}

inline Obstacle Cylinder(std::uint32_t id, Eigen::Vector3d center, double radius, double height) {
  Obstacle o;
  o.id = id;
  o.shape = ObstacleShape::kCylinder;
  o.position = center;
  o.size = {radius, 0.0, height};
  return o;
}

inline Obstacle Sphere(std::uint32_t id, Eigen::Vector3d center, double radius) {
  Obstacle o;
  o.id = id;
  o.shape = ObstacleShape::kSphere;
  o.position = center;
  o.size = {radius, 0.0, 0.0};
  return o;
}

}  // namespace activedoor::collision::test
