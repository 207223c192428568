#include "activedoor/obstacle_detection/echo_spheres.h"

#include <algorithm>

namespace activedoor::obstacle_detection {

std::vector<EchoSphere> EchoSpheres(const UltrasonicArrayGeometry& geometry,
                                    std::span<const Echo> echoes, ArrayStatus status,
                                    std::optional<double> door_angle) {
  std::vector<EchoSphere> spheres;
  const bool usable = status == ArrayStatus::kOk || status == ArrayStatus::kDegraded;
  if (!usable || !door_angle) return spheres;
  const float confidence = status == ArrayStatus::kOk ? 1.0F : 0.5F;
  const std::size_t channels = std::min(echoes.size(), kUltrasonicChannels);
  for (std::size_t i = 0; i < channels; ++i) {
    if (!echoes[i].in_range) continue;
    const double d = echoes[i].distance;
    spheres.push_back({.channel = static_cast<std::uint32_t>(i + 1),
                       .center = geometry.EchoPoint(i, d, *door_angle),
                       .radius = geometry.Radius(d),
                       .confidence = confidence});
  }
  return spheres;
}

}  // namespace activedoor::obstacle_detection
