#include "activedoor/collision/danger_levels.h"

#include <cmath>
#include <string>

namespace activedoor::collision {
namespace {

runtime::Status Bad(const std::string& key, double value, const std::string& why) {
  return runtime::Error{"collision.danger." + key + " = " + std::to_string(value) + ": " + why};
}

}  // namespace

std::string_view ToString(DangerLevel level) {
  switch (level) {
    case DangerLevel::kNone:
      return "none";
    case DangerLevel::kDamping:
      return "damping";
    case DangerLevel::kRepulsiveSpring:
      return "repulsive_spring";
    case DangerLevel::kStiffWall:
      return "stiff_wall";
    case DangerLevel::kCollision:
      return "collision";
  }
  return "?";
}

runtime::Status DangerParams::Validate() const {
  if (!(wall_clearance > 0.0)) return Bad("wall_clearance", wall_clearance, "must be > 0");
  if (!(spring_clearance > wall_clearance))
    return Bad("spring_clearance", spring_clearance, "must exceed wall_clearance");
  if (!(damping_clearance > spring_clearance))
    return Bad("damping_clearance", damping_clearance, "must exceed spring_clearance");
  if (!(dead_time >= 0.0) || !std::isfinite(dead_time))
    return Bad("dead_time", dead_time, "must be finite and >= 0");
  if (!(max_deceleration > 0.0) || !std::isfinite(max_deceleration))
    return Bad("max_deceleration", max_deceleration, "must be finite and > 0");
  return runtime::Status::Ok();
}

double StoppingAngle(const DangerParams& p, double joint_speed) {
  const double v = std::abs(joint_speed);
  return p.dead_time * v + 0.5 * v * v / p.max_deceleration;
}

DangerLevel Classify(const DangerParams& p, double distance, double margin) {
  if (distance <= 0.0) return DangerLevel::kCollision;
  if (distance <= p.wall_clearance + margin) return DangerLevel::kStiffWall;
  if (distance <= p.spring_clearance + margin) return DangerLevel::kRepulsiveSpring;
  if (distance <= p.damping_clearance + margin) return DangerLevel::kDamping;
  return DangerLevel::kNone;
}

}  // namespace activedoor::collision
