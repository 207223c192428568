// Stereo obstacles as the obstacle_set interface (idl/obstacle_set.idl): one SHAPE_BOX per
// primitive, source SOURCE_STEREO_CAMERA, the box centre in the car frame with the car's axes
// (identity orientation), full edge lengths, stamped with the image's time. Kept apart from
// the algorithm library so that stays free of the generated types.
#pragma once

#include <string>

#include "activedoor/msg/obstacle_set.h"
#include "activedoor/stereo_obstacles/stereo_obstacle_detector.h"

namespace activedoor::stereo_obstacles {

// `door` is the sample's instance key; the sequence number is the writer's to set.
msg::ObstacleSet ToObstacleSet(const StereoObstacleSet& set, const std::string& door);

}  // namespace activedoor::stereo_obstacles
