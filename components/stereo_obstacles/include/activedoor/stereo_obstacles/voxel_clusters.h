// Points -> obstacles: a voxel grid (voxels with fewer than min_voxel_points points are noise),
// connected components of occupied voxels (26-neighbourhood), clusters with fewer than
// min_cluster_voxels voxels dropped, and boxes in the car frame: one per cluster and cell of
// cell_size (so an L-shaped or long obstacle is not one loose box), each the bounding box of its
// points grown by sigma_factor sigma_Z of its farthest point plus half the sampling gap
// (pixel_stride Z / f). Cells double until the boxes fit max_primitives.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "activedoor/stereo_obstacles/point_cloud.h"

namespace activedoor::stereo_obstacles {

struct Cluster {
  std::vector<std::uint32_t> points;  // indices into the cloud
};

// One primitive of obstacle_set: a box with the car's axes, source stereo.
struct StereoObstacle {
  std::uint32_t id = 0;  // index in this frame (no tracking across frames)
  std::uint32_t cluster = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // [m] car frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    // [m] full edge lengths
  float confidence = 1.0F;
};

std::vector<Cluster> ClusterPoints(const std::vector<CloudPoint>& cloud, const StereoParams& p);

std::vector<StereoObstacle> BoxClusters(const std::vector<CloudPoint>& cloud,
                                        const std::vector<Cluster>& clusters, const StereoParams& p,
                                        double focal_length);

}  // namespace activedoor::stereo_obstacles
