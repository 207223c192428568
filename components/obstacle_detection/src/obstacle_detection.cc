#include "activedoor/obstacle_detection/obstacle_detection.h"

#include <vector>

#include "activedoor/obstacle_detection/echo_spheres.h"

namespace activedoor::obstacle_detection {
namespace {

ArrayStatus ToStatus(msg::UltrasonicArrayStatus status) {
  switch (status) {
    case msg::ULTRASONIC_OK:
      return ArrayStatus::kOk;
    case msg::ULTRASONIC_BLIND:
      return ArrayStatus::kBlind;
    case msg::ULTRASONIC_DEGRADED:
      return ArrayStatus::kDegraded;
    case msg::ULTRASONIC_FAULT:
      return ArrayStatus::kFault;
  }
  return ArrayStatus::kFault;
}

msg::Obstacle ToObstacle(const EchoSphere& s) {
  msg::Obstacle o;
  o.id(s.channel);
  o.shape(msg::SHAPE_SPHERE);
  o.source(msg::SOURCE_ULTRASONIC);
  o.pose().position().x(s.center[0]);
  o.pose().position().y(s.center[1]);
  o.pose().position().z(s.center[2]);
  o.pose().orientation().w(1.0);
  o.size().x(s.radius);
  o.size().y(s.radius);
  o.size().z(s.radius);
  o.confidence(s.confidence);
  return o;
}

}  // namespace

ObstacleDetection::ObstacleDetection(runtime::ComponentContext context)
    : Component(std::move(context)) {}

runtime::Status ObstacleDetection::OnConfigure() {
  auto mounts = ParseNumbers(mounts_.value(), 12, "parameter ultrasonic_mounts");
  if (!mounts) return mounts.status();
  auto axes = ParseNumbers(axes_.value(), 12, "parameter ultrasonic_axes");
  if (!axes) return axes.status();
  auto hinge = ParseNumbers(hinge_axis_.value(), 6, "parameter hinge_axis");
  if (!hinge) return hinge.status();
  std::array<UltrasonicMount, kUltrasonicChannels> m{};
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      m[i].position[k] = (*mounts)[3 * i + k];
      m[i].axis[k] = (*axes)[3 * i + k];
    }
  }
  const Vec3 lower{(*hinge)[0], (*hinge)[1], (*hinge)[2]};
  const Vec3 upper{(*hinge)[3], (*hinge)[4], (*hinge)[5]};
  auto geometry = UltrasonicArrayGeometry::Create(
      m, lower, upper,
      {.half_angle = half_angle_, .min_radius = min_radius_, .max_radius = max_radius_});
  if (!geometry) return runtime::Error{"obstacle_detection parameters: " + geometry.message()};
  geometry_.emplace(*geometry);
  return {};
}

std::optional<double> ObstacleDetection::DoorAngle() const {
  const msg::SensorFrame* frame = sensor_frame_.latest();
  if (frame == nullptr || frame->joint_angle().empty()) return std::nullopt;
  const auto age_ns = (Now() - sensor_frame_.received_at()).count();
  if (age_ns > static_cast<std::int64_t>(angle_timeout_ms_ * 1e6)) return std::nullopt;
  const std::uint32_t bit = 1u << static_cast<unsigned>(msg::SENSOR_POTENTIOMETER);
  if ((frame->valid_mask() & bit) == 0) return std::nullopt;
  return frame->joint_angle()[0];
}

// An obstacle set says "this is all there is": an empty one is free space. So none is published
// for ranges that are invalid, from a blind or faulty array, or without a known door angle; the
// set's absence lets its readers' freshness limits turn the surroundings into "unknown".
void ObstacleDetection::OnRanges(const msg::UltrasonicRanges& ranges) {
  const ArrayStatus status = ToStatus(ranges.status());
  const std::optional<double> angle = DoorAngle();
  const bool usable = status == ArrayStatus::kOk || status == ArrayStatus::kDegraded;
  if (!ranges.valid() || !usable || !angle) return;
  std::vector<Echo> echoes;
  for (const auto& e : ranges.echoes()) echoes.push_back({e.in_range(), e.distance()});
  std::vector<msg::Obstacle> obstacles;
  for (const EchoSphere& s : EchoSpheres(*geometry_, echoes, status, angle)) {
    obstacles.push_back(ToObstacle(s));
  }
  sample_.obstacles(std::move(obstacles));
  (void)obstacle_set_.Publish(sample_);
}

}  // namespace activedoor::obstacle_detection
