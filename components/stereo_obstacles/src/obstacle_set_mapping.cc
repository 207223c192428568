#include "activedoor/stereo_obstacles/obstacle_set_mapping.h"

#include <vector>

namespace activedoor::stereo_obstacles {

msg::ObstacleSet ToObstacleSet(const StereoObstacleSet& set, const std::string& door) {
  msg::ObstacleSet out;
  out.header().door(door);
  out.header().stamp_ns(static_cast<unsigned long long>(set.stamp_ns));
  std::vector<msg::Obstacle> obstacles;
  obstacles.reserve(set.obstacles.size());
  for (const StereoObstacle& s : set.obstacles) {
    msg::Obstacle o;
    o.id(s.id);
    o.shape(msg::SHAPE_BOX);
    o.source(msg::SOURCE_STEREO_CAMERA);
    o.pose().position().x(s.center.x());
    o.pose().position().y(s.center.y());
    o.pose().position().z(s.center.z());
    o.pose().orientation().w(1.0);
    o.size().x(s.size.x());
    o.size().y(s.size.y());
    o.size().z(s.size.z());
    o.confidence(s.confidence);
    obstacles.push_back(o);
  }
  out.obstacles(std::move(obstacles));
  return out;
}

}  // namespace activedoor::stereo_obstacles
