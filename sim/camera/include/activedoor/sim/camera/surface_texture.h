// A procedural texture anchored on the surfaces (not on the image), so both cameras of a pair
// see the same pattern at the same place and block matching can lock onto it: seeded 3-D value
// noise summed over octaves from 16 cm down to 5 mm cells. Octaves finer than about two pixels
// at the surface are faded out (analytic anti-aliasing, like mip-mapping), so a distant or
// slanted surface does not alias into view-dependent noise.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace activedoor::sim::camera {

class SurfaceTexture {
 public:
  explicit SurfaceTexture(std::uint64_t seed) : seed_(seed) {}

  // Albedo in [0.1, 0.9] at `local` [m] (the surface's own frame) for surface `surface`
  // (a different pattern per surface), seen with a pixel footprint of `footprint` [m].
  double Albedo(const Eigen::Vector3d& local, int surface, double footprint) const;

 private:
  double ValueNoise(const Eigen::Vector3d& p, std::uint64_t salt) const;  // in [-1, 1]
  std::uint64_t seed_;
};

}  // namespace activedoor::sim::camera
