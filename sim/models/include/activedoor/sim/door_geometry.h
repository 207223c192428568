// Geometry of a door and the car body around it, for collision checking and rendering
// (thesis 3.3.1: a door hull of 64 vertices and ten oriented boxes bounding the car body).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/door_pose.h"
#include "activedoor/sim/oriented_box.h"

namespace activedoor::sim {

// The door hull is the side-view outline of the door (x rearward, z up, in the door frame of
// door_pose.h) extruded between an outer and an inner skin (y), so 2 n vertices for an
// outline of n points; its convex hull bounds the door. The body boxes are in the car frame.
class DoorGeometry {
 public:
  static runtime::Expected<DoorGeometry> Load(const std::string& path);

  const std::vector<Eigen::Vector3d>& hull() const { return hull_; }  // door frame [m]
  const std::vector<OrientedBox>& body() const { return body_; }      // car frame
  std::vector<Eigen::Vector3d> HullInCar(const DoorPose& pose) const;
  // Smallest and largest door-frame coordinates of the hull.
  Eigen::Vector3d hull_min() const;
  Eigen::Vector3d hull_max() const;
  // [m] The largest distance of a hull vertex from an axis through the door frame's origin
  // along `axis` (unit): with the hinge axis, the door's longest lever.
  double MaxLever(const Eigen::Vector3d& axis) const;

 private:
  DoorGeometry(std::vector<Eigen::Vector3d> hull, std::vector<OrientedBox> body)
      : hull_(std::move(hull)), body_(std::move(body)) {}

  std::vector<Eigen::Vector3d> hull_;
  std::vector<OrientedBox> body_;
};

}  // namespace activedoor::sim
