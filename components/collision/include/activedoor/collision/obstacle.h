// An obstacle primitive as the obstacle detection publishes it (idl/obstacle_set.idl, one field
// per message field), so a thin component copies an ObstacleSet sample into this without
// interpretation. The primitive is already sized by the detector's uncertainty; the checker may
// add a uniform inflation on top (CheckerParams::extra_inflation).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace activedoor::collision {

enum class ObstacleShape {
  kBox,      // size = full edge lengths along the pose axes
  kSphere,   // size.x = radius
  kCylinder  // size.x = radius, size.z = full height along the pose z axis
};

enum class ObstacleSource { kStereoCamera, kUltrasonic, kVehicleBody, kSimulation };

struct Obstacle {
  std::uint32_t id = 0;  // stable while the obstacle is tracked
  ObstacleShape shape = ObstacleShape::kBox;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] centre, vehicle body frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // [m] see ObstacleShape
  float confidence = 1.0F;                         // [1] 0..1
  ObstacleSource source = ObstacleSource::kSimulation;
};

}  // namespace activedoor::collision
