// The door's collision geometry: a convex hull per door link (vertices and faces, as FCL's
// Convex wants them) and the oriented boxes that bound the car body (thesis 3.3.1: a door hull
// of 64 vertices and ten boxes). Loaded from the door geometry file through the simulator's
// plain loader (sim/models door_geometry.h), so the file has one reader.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"

namespace activedoor::collision {

// A convex polytope: `faces` encodes `face_count` faces as [n, i_1 .. i_n, n, ...], vertex
// indices counter-clockwise seen from outside (FCL's Convex encoding).
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;  // [m] link frame
  std::vector<int> faces;
  int face_count = 0;
};

// The hull of points that lie on an outline extruded along the link's y axis (the door's two
// skins): the 2-D convex hull of their (x, z) coordinates, extruded over their y range. For
// points on exactly two skins this is their convex hull; for any other points it is a prism
// that contains them, so still a conservative bound. Fails for fewer than three distinct
// (x, z) points or a zero thickness.
runtime::Expected<ConvexHull> ExtrudedHull(const std::vector<Eigen::Vector3d>& points);

struct BodyBox {
  std::string name;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // [m] car frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // [m] along the box axes
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // box axes in the car frame
};

struct DoorCollisionGeometry {
  ConvexHull hull;            // door frame (origin on the hinge axis, see sim/door_pose.h)
  std::vector<BodyBox> body;  // car frame
};

// Reads a door geometry file (schema activedoor.sim.door_geometry/1); errors name the file.
runtime::Expected<DoorCollisionGeometry> LoadDoorCollisionGeometry(const std::string& path);

}  // namespace activedoor::collision
