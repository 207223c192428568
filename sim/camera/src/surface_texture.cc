#include "activedoor/sim/camera/surface_texture.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace activedoor::sim::camera {
namespace {

// splitmix64: a cheap, well-mixed hash of a lattice point.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double Fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

constexpr std::array<double, 6> kCells = {0.16, 0.08, 0.04, 0.02, 0.01, 0.005};  // [m]

}  // namespace

double SurfaceTexture::ValueNoise(const Eigen::Vector3d& p, std::uint64_t salt) const {
  const double fx = std::floor(p.x());
  const double fy = std::floor(p.y());
  const double fz = std::floor(p.z());
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const auto iz = static_cast<std::int64_t>(fz);
  const double u = Fade(p.x() - fx);
  const double v = Fade(p.y() - fy);
  const double w = Fade(p.z() - fz);
  auto lattice = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    std::uint64_t h = Mix(seed_ ^ salt);
    h = Mix(h ^ static_cast<std::uint64_t>(x));
    h = Mix(h ^ static_cast<std::uint64_t>(y));
    h = Mix(h ^ static_cast<std::uint64_t>(z));
    return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  };
  auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double x00 = lerp(lattice(ix, iy, iz), lattice(ix + 1, iy, iz), u);
  const double x10 = lerp(lattice(ix, iy + 1, iz), lattice(ix + 1, iy + 1, iz), u);
  const double x01 = lerp(lattice(ix, iy, iz + 1), lattice(ix + 1, iy, iz + 1), u);
  const double x11 = lerp(lattice(ix, iy + 1, iz + 1), lattice(ix + 1, iy + 1, iz + 1), u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

double SurfaceTexture::Albedo(const Eigen::Vector3d& local, int surface, double footprint) const {
  double sum = 0.0;
  double weight_sum = 0.0;
  for (std::size_t i = 0; i < kCells.size(); ++i) {
    const double cell = kCells[i];
    // Full weight at >= 4 pixels per cell, none at <= 2.
    const double w = std::clamp((cell / footprint - 2.0) / 2.0, 0.0, 1.0);
    if (w <= 0.0) break;
    // Equal amplitude per octave: the finest visible cells carry as much contrast as the
    // coarse ones, which is what a matching window of a few pixels sees.
    sum += w * ValueNoise(local / cell, static_cast<std::uint64_t>(surface) * 16 + i);
    weight_sum += 1.0;
  }
  const double n = weight_sum > 0.0 ? sum / std::sqrt(weight_sum) : 0.0;  // std ~0.3
  return std::clamp(0.5 + 0.6 * n, 0.1, 0.9);
}

}  // namespace activedoor::sim::camera
