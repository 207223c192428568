// The geometric core: door links (convex hulls) against the obstacle set, on FCL 0.7. The
// obstacle set changes slowly and the door moves every cycle, so the set keeps per obstacle what
// a query needs without the narrow phase (its bounding sphere); a query transforms those
// centres into the link's frame once and bounds every obstacle's distance from below by the
// link's own box (tight for a thin door, unlike the car-frame box of a turned door a tree of
// car-frame boxes would see). One linear pass over a thousand centres costs less than walking
// such a tree, and the bounds decide which pairs need the narrow phase: only those that could
// change the answer. FCL stays behind this header.
//
// Queries are const and keep no state between calls (scratch buffers are per thread), so
// several threads may query one scene. For a door with several links, call them per link with
// that link's pose.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "activedoor/collision/door_hull.h"
#include "activedoor/collision/obstacle.h"

namespace activedoor::collision {

// One door link against one obstacle.
struct Proximity {
  int obstacle = -1;     // index into the obstacle set
  std::uint32_t id = 0;  // the obstacle's id
  // [m] >= 0 apart, < 0: minus the penetration depth (of a box or cylinder the lesser of FCL's,
  // along the line of centres, and its bounding sphere's: never less than the least depth).
  double distance = 0.0;
  Eigen::Vector3d point_door = Eigen::Vector3d::Zero();      // [m] car frame
  Eigen::Vector3d point_obstacle = Eigen::Vector3d::Zero();  // [m] car frame
};

// A revolute motion of a link: a turn by -s * delta about `axis` (unit) through `point`, s = +1
// or -1 the direction (the swing door's convention of sim/door_pose.h: opening turns by -phi
// about the axis from the lower to the upper hinge).
struct RevoluteSweep {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // [m] car frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, car frame
  int direction = 1;                                // +1 or -1
  double max_angle = 0.0;                           // [rad] >= 0, how far to look
};

class CollisionScene {
 public:
  // `links`: one hull per door link (link frame). `extra_inflation` [m] >= 0 is added to every
  // obstacle on top of the detector's own sizing.
  explicit CollisionScene(std::vector<ConvexHull> links, double extra_inflation = 0.0);
  ~CollisionScene();
  CollisionScene(CollisionScene&&) noexcept;
  CollisionScene& operator=(CollisionScene&&) noexcept;
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  // Replaces the obstacle set. When only poses changed (same ids, shapes and sizes in the same
  // order) the FCL objects are moved, else rebuilt.
  void SetObstacles(const std::vector<Obstacle>& obstacles);
  const std::vector<Obstacle>& obstacles() const;
  int link_count() const;
  const ConvexHull& link(int index) const;

  // Every obstacle within `radius` [m] of the link at `pose` (link frame -> car frame), with
  // nearest points; colliding ones with their penetration depth. Unordered.
  std::vector<Proximity> Near(int link, const Eigen::Isometry3d& pose, double radius) const;
  // The nearest obstacle of the whole set (obstacle -1 and +inf distance when there is none).
  Proximity Nearest(int link, const Eigen::Isometry3d& pose) const;
  // One pair, without the broad phase (also the baseline of the benchmark).
  Proximity Between(int link, const Eigen::Isometry3d& pose, int obstacle) const;
  // Per obstacle (into `bounds`, resized to the set) a lower bound [m] on the distance Between()
  // returns for the link at `pose`: the link's box against the obstacle's bounding sphere,
  // lowered by the pair functions' tolerance. It holds for penetration too (Between() never
  // answers deeper than the bounding sphere reaches into the hull).
  void LowerBounds(int link, const Eigen::Isometry3d& pose, std::vector<double>& bounds) const;

  // [rad] How far the link can turn along `sweep` from `pose` before it comes within
  // `clearance` [m] of an obstacle: sweep.max_angle when nothing is in the way, 0 when it is
  // already that close. Conservative advancement with separating planes: each step turns the
  // link exactly until a hull vertex reaches the plane that separates it from the obstacle
  // (closed form per vertex), so every step is certified collision-free and the answer never
  // exceeds the true free angle; it stops when a step falls below kMinAdvancement [rad] or
  // after kMaxAdvancementSteps steps (still certified).
  double FreeRotation(int link, const Eigen::Isometry3d& pose, const RevoluteSweep& sweep,
                      double clearance = 0.0) const;
  // The same for one obstacle (+inf when it is not reached within sweep.max_angle).
  double FreeRotationTo(int link, const Eigen::Isometry3d& pose, const RevoluteSweep& sweep,
                        int obstacle, double clearance = 0.0) const;

  static constexpr int kMaxAdvancementSteps = 64;
  static constexpr double kMinAdvancement = 1e-6;  // [rad] below this a step counts as contact

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The order of "nearest": the smaller distance, then the smaller obstacle index (so that any
// visiting order gives the answer of a loop over the set in index order).
bool Nearer(const Proximity& a, const Proximity& b);
// Whether an obstacle whose distance is at least `bound` could be Nearer() than `than`.
bool CouldBeNearer(double bound, int obstacle, const Proximity& than);

}  // namespace activedoor::collision
