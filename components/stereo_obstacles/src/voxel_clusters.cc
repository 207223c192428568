#include "activedoor/stereo_obstacles/voxel_clusters.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace activedoor::stereo_obstacles {
namespace {

// 21 bits per axis, offset so that +-50 km of voxels stay positive.
std::uint64_t Key(const Eigen::Vector3f& p, double size) {
  auto axis = [&](float x) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / size)) + (1 << 20)) &
           0x1FFFFF;
  };
  return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

std::uint64_t Neighbour(std::uint64_t key, int dx, int dy, int dz) {
  const auto x = static_cast<std::int64_t>((key >> 42) & 0x1FFFFF) + dx;
  const auto y = static_cast<std::int64_t>((key >> 21) & 0x1FFFFF) + dy;
  const auto z = static_cast<std::int64_t>(key & 0x1FFFFF) + dz;
  return (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) |
         static_cast<std::uint64_t>(z);
}

struct Voxel {
  std::vector<std::uint32_t> points;
  int cluster = -1;
};

}  // namespace

std::vector<Cluster> ClusterPoints(const std::vector<CloudPoint>& cloud, const StereoParams& p) {
  std::unordered_map<std::uint64_t, Voxel> voxels;
  voxels.reserve(cloud.size() / 4 + 16);
  for (std::uint32_t i = 0; i < cloud.size(); ++i)
    voxels[Key(cloud[i].car, p.voxel_size)].points.push_back(i);
  // Keys in a fixed order, so cluster numbering does not depend on the hash table.
  std::vector<std::uint64_t> occupied;
  for (const auto& [key, voxel] : voxels)
    if (static_cast<int>(voxel.points.size()) >= p.min_voxel_points) occupied.push_back(key);
  std::sort(occupied.begin(), occupied.end());
  std::vector<Cluster> clusters;
  std::vector<std::uint64_t> stack;
  int next = 0;
  for (const std::uint64_t seed : occupied) {
    if (voxels[seed].cluster >= 0) continue;
    Cluster cluster;
    int voxel_count = 0;
    stack.assign(1, seed);
    voxels[seed].cluster = next;
    while (!stack.empty()) {
      const std::uint64_t key = stack.back();
      stack.pop_back();
      Voxel& v = voxels[key];
      ++voxel_count;
      cluster.points.insert(cluster.points.end(), v.points.begin(), v.points.end());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            auto it = voxels.find(Neighbour(key, dx, dy, dz));
            if (it == voxels.end() || it->second.cluster >= 0 ||
                static_cast<int>(it->second.points.size()) < p.min_voxel_points)
              continue;
            it->second.cluster = next;
            stack.push_back(it->first);
          }
    }
    if (voxel_count >= p.min_cluster_voxels) {
      clusters.push_back(std::move(cluster));
      ++next;
    } else {
      ++next;  // its voxels stay marked; the number is simply unused
    }
  }
  return clusters;
}

std::vector<StereoObstacle> BoxClusters(const std::vector<CloudPoint>& cloud,
                                        const std::vector<Cluster>& clusters, const StereoParams& p,
                                        double focal_length) {
  struct Cell {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9F);
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(-1e9F);
    float grow = 0.0F;
  };
  double cell_size = p.cell_size;
  for (;;) {
    std::vector<StereoObstacle> boxes;
    for (std::uint32_t c = 0; c < clusters.size(); ++c) {
      std::unordered_map<std::uint64_t, Cell> cells;
      for (const std::uint32_t i : clusters[c].points) {
        const CloudPoint& pt = cloud[i];
        Cell& cell = cells[Key(pt.car, cell_size)];
        cell.lo = cell.lo.cwiseMin(pt.car);
        cell.hi = cell.hi.cwiseMax(pt.car);
        const auto grow = static_cast<float>(p.sigma_factor * pt.sigma_z +
                                             0.5 * p.pixel_stride * pt.depth / focal_length);
        cell.grow = std::max(cell.grow, grow);
      }
      std::vector<std::uint64_t> keys;
      for (const auto& [key, cell] : cells) keys.push_back(key);
      std::sort(keys.begin(), keys.end());
      for (const std::uint64_t key : keys) {
        const Cell& cell = cells[key];
        StereoObstacle box;
        box.id = static_cast<std::uint32_t>(boxes.size());
        box.cluster = c;
        box.center = (0.5F * (cell.lo + cell.hi)).cast<double>();
        box.size = (cell.hi - cell.lo + Eigen::Vector3f::Constant(2.0F * cell.grow)).cast<double>();
        boxes.push_back(box);
      }
    }
    if (static_cast<int>(boxes.size()) <= p.max_primitives) return boxes;
    // More clusters than the bound even with one box each: keep the first ones (sorted by
    // voxel key, a fixed order); obstacle_set cannot carry more.
    if (cell_size > 1000.0) {
      boxes.resize(static_cast<std::size_t>(p.max_primitives));
      return boxes;
    }
    cell_size *= 2.0;
  }
}

}  // namespace activedoor::stereo_obstacles
