#include "activedoor/obstacle_detection/ultrasonic_array.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace activedoor::obstacle_detection {
namespace {

double Norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

Vec3 Scaled(const Vec3& v, double s) { return {v[0] * s, v[1] * s, v[2] * s}; }

}  // namespace

runtime::Expected<UltrasonicArrayGeometry> UltrasonicArrayGeometry::Create(
    std::span<const UltrasonicMount, kUltrasonicChannels> mounts, const Vec3& hinge_lower,
    const Vec3& hinge_upper, const UltrasonicCone& cone) {
  UltrasonicArrayGeometry g;
  for (std::size_t i = 0; i < kUltrasonicChannels; ++i) {
    const double n = Norm(mounts[i].axis);
    if (!(n > 1e-9)) {
      return runtime::Error{"ultrasonic channel " + std::to_string(i + 1) + ": zero axis"};
    }
    g.mounts_[i] = {mounts[i].position, Scaled(mounts[i].axis, 1.0 / n)};
  }
  const Vec3 axis{hinge_upper[0] - hinge_lower[0], hinge_upper[1] - hinge_lower[1],
                  hinge_upper[2] - hinge_lower[2]};
  const double n = Norm(axis);
  if (!(n > 1e-6)) return runtime::Error{"hinge axis: the lower and upper hinge points coincide"};
  g.hinge_lower_ = hinge_lower;
  g.hinge_axis_ = Scaled(axis, 1.0 / n);
  if (!(cone.half_angle > 0.0 && cone.half_angle < 1.5)) {
    return runtime::Error{"ultrasonic cone half angle " + std::to_string(cone.half_angle) +
                          " rad: expected in (0, 1.5)"};
  }
  if (!(cone.min_radius >= 0.0 && cone.max_radius >= cone.min_radius)) {
    return runtime::Error{"ultrasonic radius bounds: expected 0 <= min_radius <= max_radius"};
  }
  g.cone_ = cone;
  return g;
}

UltrasonicArrayGeometry UltrasonicArrayGeometry::Defaults() {
  return *Create(kDefaultUltrasonicMounts, kDefaultHingeLower, kDefaultHingeUpper, {});
}

Vec3 UltrasonicArrayGeometry::Rotate(const Vec3& v, double phi) const {
  // Rodrigues: turn by theta = -phi about the unit hinge axis k.
  const Vec3& k = hinge_axis_;
  const double c = std::cos(-phi), s = std::sin(-phi);
  const Vec3 kxv{k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  const double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  Vec3 r{};
  for (int i = 0; i < 3; ++i) r[i] = v[i] * c + kxv[i] * s + k[i] * kv * (1.0 - c);
  return r;
}

Vec3 UltrasonicArrayGeometry::MountInCar(std::size_t channel, double phi) const {
  const Vec3 p = Rotate(mounts_[channel].position, phi);
  return {hinge_lower_[0] + p[0], hinge_lower_[1] + p[1], hinge_lower_[2] + p[2]};
}

Vec3 UltrasonicArrayGeometry::AxisInCar(std::size_t channel, double phi) const {
  return Rotate(mounts_[channel].axis, phi);
}

Vec3 UltrasonicArrayGeometry::EchoPoint(std::size_t channel, double distance, double phi) const {
  const Vec3 m = MountInCar(channel, phi);
  const Vec3 a = AxisInCar(channel, phi);
  return {m[0] + distance * a[0], m[1] + distance * a[1], m[2] + distance * a[2]};
}

double UltrasonicArrayGeometry::Radius(double distance) const {
  return std::clamp(distance * std::tan(cone_.half_angle), cone_.min_radius, cone_.max_radius);
}

runtime::Expected<std::vector<double>> ParseNumbers(const std::string& text, std::size_t count,
                                                    const std::string& what) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::istringstream in(spaced);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
      return runtime::Error{what + ": '" + token + "' is not a number (in '" + text + "')"};
    }
    out.push_back(v);
  }
  if (out.size() != count) {
    return runtime::Error{what + ": " + std::to_string(out.size()) + " numbers in '" + text +
                          "', expected " + std::to_string(count)};
  }
  return out;
}

std::string FormatNumbers(std::span<const double> numbers) {
  std::string out;
  for (double v : numbers) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    // Shortest form that reads back the same.
    for (int precision = 1; precision <= 17; ++precision) {
      char shorter[32];
      std::snprintf(shorter, sizeof shorter, "%.*g", precision, v);
      if (std::strtod(shorter, nullptr) == v) {
        std::snprintf(text, sizeof text, "%s", shorter);
        break;
      }
    }
    if (!out.empty()) out += ' ';
    out += text;
  }
  return out;
}

std::string DefaultUltrasonicMountsText() {
  std::vector<double> v;
  for (const auto& m : kDefaultUltrasonicMounts)
    v.insert(v.end(), m.position.begin(), m.position.end());
  return FormatNumbers(v);
}

std::string DefaultUltrasonicAxesText() {
  std::vector<double> v;
  for (const auto& m : kDefaultUltrasonicMounts) v.insert(v.end(), m.axis.begin(), m.axis.end());
  return FormatNumbers(v);
}

std::string DefaultHingeAxisText() {
  std::vector<double> v(kDefaultHingeLower.begin(), kDefaultHingeLower.end());
  v.insert(v.end(), kDefaultHingeUpper.begin(), kDefaultHingeUpper.end());
  return FormatNumbers(v);
}

}  // namespace activedoor::obstacle_detection
