// Where the ultrasonic array's echoes are: the sensors' mount points and axes in the door frame,
// the hinge axis in the car frame, and the model of a sensor's uncertainty. Shared by obstacle
// detection (which turns distances into obstacles) and the simulator (which computes the
// distances), so both use the same mounts.
//
// Frames (sim/models door_pose.h): the car frame of thesis Tab. B.1 (x rearward, y right, z up);
// the door frame has its origin at the lower hinge point and the car's axes while the door is
// closed. The 1-DOF door at angle phi is the door frame turned by -phi about the hinge axis
// (lower -> upper hinge point): p_car = hinge_lower + R(axis, -phi) p_door.
//
// Default mounts: the lower edge of the BMW 6 coupe door of sim/params/door_geometry_bmw6.yaml
// (outline z = -0.34 .. -0.27 m there), 2 cm above the edge on the outer skin (y = -0.03 m),
// channel 1 near the hinge (x = 0.30 m) to channel 4 near the tip (x = 1.25 m), each looking
// outboard (-y of the door frame, the direction the door swings into). Default hinge: Tab. B.1,
// as sim/params/swing_door_bmw3_like.yaml.
//
// Uncertainty: an echo is the nearest reflector anywhere in the sensor's cone, so its position
// across the axis is unknown up to the cone's half-width at that distance. The obstacle is a
// sphere on the axis at the echo distance with radius
//   r = clamp(d tan(half_angle), min_radius, max_radius).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"

namespace activedoor::obstacle_detection {

using Vec3 = std::array<double, 3>;

// Ultrasonic_Distance carries four echoes along the door's lower edge.
inline constexpr std::size_t kUltrasonicChannels = 4;

struct UltrasonicMount {
  Vec3 position;  // [m] door frame
  Vec3 axis;      // door frame, the direction the sensor looks (normalised on Create)
};

inline constexpr std::array<UltrasonicMount, kUltrasonicChannels> kDefaultUltrasonicMounts{{
    {{0.30, -0.03, -0.32}, {0.0, -1.0, 0.0}},
    {{0.65, -0.03, -0.32}, {0.0, -1.0, 0.0}},
    {{1.00, -0.03, -0.31}, {0.0, -1.0, 0.0}},
    {{1.25, -0.03, -0.25}, {0.0, -1.0, 0.0}},
}};
inline constexpr Vec3 kDefaultHingeLower{0.6931, -0.8578, 0.1375};  // [m] car frame, Tab. B.1
inline constexpr Vec3 kDefaultHingeUpper{0.6959, -0.8495, 0.4574};  // [m] car frame, Tab. B.1

struct UltrasonicCone {
  double half_angle = 0.26;  // [rad] ~15 deg
  double min_radius = 0.02;  // [m]
  double max_radius = 0.30;  // [m]
};

class UltrasonicArrayGeometry {
 public:
  // Errors: a zero axis, hinge points that coincide, a cone out of range (names which).
  static runtime::Expected<UltrasonicArrayGeometry> Create(
      std::span<const UltrasonicMount, kUltrasonicChannels> mounts, const Vec3& hinge_lower,
      const Vec3& hinge_upper, const UltrasonicCone& cone);
  static UltrasonicArrayGeometry Defaults();

  // [m] the mount point of `channel` (0..3) in the car frame at door angle phi [rad].
  Vec3 MountInCar(std::size_t channel, double phi) const;
  // The sensor's axis in the car frame at door angle phi.
  Vec3 AxisInCar(std::size_t channel, double phi) const;
  // [m] the echo of `distance` [m] on channel's axis, in the car frame.
  Vec3 EchoPoint(std::size_t channel, double distance, double phi) const;
  // [m] the sphere radius of an echo at `distance` (see above).
  double Radius(double distance) const;
  const std::array<UltrasonicMount, kUltrasonicChannels>& mounts() const { return mounts_; }

 private:
  UltrasonicArrayGeometry() = default;
  Vec3 Rotate(const Vec3& v, double phi) const;
  std::array<UltrasonicMount, kUltrasonicChannels> mounts_{};
  Vec3 hinge_lower_{};
  Vec3 hinge_axis_{};  // unit
  UltrasonicCone cone_;
};

// `count` whitespace- or comma-separated numbers of `text`; the error names `what`.
runtime::Expected<std::vector<double>> ParseNumbers(const std::string& text, std::size_t count,
                                                    const std::string& what);
// The numbers as "a b c ...", shortest round-tripping form.
std::string FormatNumbers(std::span<const double> numbers);
// The default mounts as 12 numbers (x y z per channel) and their axes likewise.
std::string DefaultUltrasonicMountsText();
std::string DefaultUltrasonicAxesText();
// lower x y z, upper x y z.
std::string DefaultHingeAxisText();

}  // namespace activedoor::obstacle_detection
