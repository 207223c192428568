// One ultrasonic measurement as obstacle primitives: a sphere per channel with an echo, centred
// on the sensor's axis at the echo distance in the car frame at the door angle, its radius the
// cone's half-width there (UltrasonicArrayGeometry). Confidence 1 while the array reports Ok,
// 0.5 while Degraded (reduced range or accuracy). No spheres at all while the array is Blind or
// in Fault (no echo can be trusted) or without a known door angle (the echoes cannot be placed).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "activedoor/obstacle_detection/ultrasonic_array.h"

namespace activedoor::obstacle_detection {

enum class ArrayStatus { kOk, kBlind, kDegraded, kFault };

struct Echo {
  bool in_range = false;  // false: no echo within the sensor's range
  double distance = 0.0;  // [m] along the sensor's axis
};

struct EchoSphere {
  std::uint32_t channel = 0;  // 1..kUltrasonicChannels
  Vec3 center{};              // [m] car frame
  double radius = 0.0;        // [m]
  float confidence = 0.0F;    // [1]
};

// `echoes[i]` is channel i + 1; echoes beyond the geometry's channels are ignored.
// `door_angle` [rad], nullopt when unknown.
std::vector<EchoSphere> EchoSpheres(const UltrasonicArrayGeometry& geometry,
                                    std::span<const Echo> echoes, ArrayStatus status,
                                    std::optional<double> door_angle);

}  // namespace activedoor::obstacle_detection
