// The pruned queries (bounds skip the narrow phase of obstacles that cannot change the answer)
// against naive loops over every door-obstacle pair, on random dense scenes (a post of stacked
// cylinders, a bush of spheres, a few boxes) around the shipped door hull, fixed seeds.
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "activedoor/collision/swing_door_collision.h"
#include "test_shapes.h"

namespace activedoor::collision {
namespace {

// FCL's GJK stops within its distance tolerance of 1e-6 m; 1e-5 leaves room for rounding.
constexpr double kGjkTol = 1e-5;
// [rad] The advancement stops a step short of contact when the step falls below
// kMinAdvancement; its separating planes sit kPlaneSlack (1e-5 m) inside the gap, about 1e-5 rad
// at a lever of 1 m. A pruned and an unpruned search may differ by that much, no more.
constexpr double kAngleTol = 1e-4;

std::vector<Obstacle> DenseScene(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto place = [&](double r_lo, double r_hi) {
    const double r = r_lo + (r_hi - r_lo) * u(rng), bearing = 0.1 + 1.1 * u(rng);
    return Eigen::Vector3d(r * std::cos(bearing), -r * std::sin(bearing), 0.0);
  };
  std::vector<Obstacle> out;
  const Eigen::Vector3d post = place(0.8, 1.6);
  for (int i = 0; i < count / 10; ++i)
    out.push_back(test::Cylinder(static_cast<std::uint32_t>(out.size()),
                                 post + Eigen::Vector3d(0, 0, -0.4 + 0.02 * (i + 0.5)),
                                 0.06 + 0.02 * u(rng), 0.02));
  for (int i = 0; i < 3; ++i)
    out.push_back(test::Box(static_cast<std::uint32_t>(out.size()),
                            place(0.5, 1.5) + Eigen::Vector3d(0, 0, 0.6 * u(rng)),
                            {0.1 + 0.2 * u(rng), 0.1, 0.2}, u(rng)));
  const Eigen::Vector3d bush = place(0.6, 1.4) + Eigen::Vector3d(0, 0, 0.2);
  std::normal_distribution<double> spread(0.0, 0.18);
  while (static_cast<int>(out.size()) < count)
    out.push_back(test::Sphere(static_cast<std::uint32_t>(out.size()),
                               bush + Eigen::Vector3d(spread(rng), spread(rng), spread(rng)),
                               0.03 + 0.05 * u(rng)));
  return out;
}

SwingDoorCollision ShippedDoor() {
  auto geometry = LoadDoorCollisionGeometry(ACTIVEDOOR_SIM_PARAMS_DIR "/door_geometry_bmw6.yaml");
  EXPECT_TRUE(geometry.ok()) << geometry.message();
  geometry->body.clear();  // the body is the clamping check's, not this test's
  SwingDoorCollisionParams p;
  p.hinge_lower = Eigen::Vector3d::Zero();
  p.hinge_upper = Eigen::Vector3d(0.01, 0.03, 1.0);  // tilted as real hinges are
  p.open_angle = 1.2;
  return std::move(SwingDoorCollision::Create(*geometry, p).value());
}

// The naive answers: every pair through Between(), in index order.
struct Naive {
  Proximity nearest;
  DangerLevel level = DangerLevel::kNone;
  int worst = -1;
};

Naive NaiveCheck(const SwingDoorCollision& door, const SwingDoorState& s) {
  const auto& p = door.params();
  const Eigen::Vector3d axis = (p.hinge_upper - p.hinge_lower).normalized();
  const Eigen::Isometry3d pose = door.DoorPose(s.angle);
  const double margin = door.max_lever() * StoppingAngle(p.danger, s.velocity);
  Naive out;
  out.nearest.distance = std::numeric_limits<double>::infinity();
  double worst_distance = 0.0;
  for (int i = 0; i < static_cast<int>(door.scene().obstacles().size()); ++i) {
    const Proximity q = door.scene().Between(0, pose, i);
    if (q.distance < out.nearest.distance) out.nearest = q;
    Eigen::Vector3d towards = q.point_obstacle - q.point_door;
    towards = towards.norm() < 1e-12
                  ? Eigen::Vector3d::Zero()
                  : Eigen::Vector3d((q.distance < 0 ? -1.0 : 1.0) * towards.normalized());
    const double closing = (-s.velocity * axis).cross(q.point_door - p.hinge_lower).dot(towards);
    const DangerLevel level = Classify(p.danger, q.distance, closing > 0.0 ? margin : 0.0);
    if (level > out.level ||
        (level == out.level && level != DangerLevel::kNone && q.distance < worst_distance)) {
      out.level = level;
      out.worst = i;
      worst_distance = q.distance;
    }
  }
  return out;
}

TEST(PrunedCheck, EqualsTheNaiveLoopOverEveryPairOnDenseRandomScenes) {
  SwingDoorCollision door = ShippedDoor();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.0, 1.2), speed(-1.5, 1.5);
  int colliding = 0, zoned = 0;
  for (int scene = 0; scene < 30; ++scene) {
    door.SetObstacles(DenseScene(rng, 300));
    for (int k = 0; k < 40; ++k) {
      const SwingDoorState s{angle(rng), speed(rng), 0};
      const SwingDoorCollisionReport r = door.Check(s);
      const Naive n = NaiveCheck(door, s);
      // The same pair function on both sides: the same numbers, not merely close ones.
      ASSERT_EQ(r.nearest.obstacle, n.nearest.obstacle) << "scene " << scene << " pose " << k;
      ASSERT_EQ(r.nearest.distance, n.nearest.distance);
      ASSERT_EQ(r.level, n.level) << "scene " << scene << " pose " << k;
      ASSERT_EQ(r.worst.proximity.obstacle, n.worst);
      colliding += r.level == DangerLevel::kCollision;
      zoned += r.level != DangerLevel::kNone && r.level != DangerLevel::kCollision;
    }
  }
  // The scenes exercise both kinds of answer (else the comparison proves little).
  EXPECT_GT(colliding, 50);
  EXPECT_GT(zoned, 50);
}

TEST(PrunedCheck, NearestDistanceEqualsFclsOwnLoopWhereTheDoorIsClear) {
  // Independent of the library's pair functions: FCL's GJK on every pair (spheres too).
  SwingDoorCollision door = ShippedDoor();
  const ConvexHull& hull = door.scene().link(0);
  auto convex = std::make_shared<fcl::Convexd>(
      std::make_shared<const std::vector<Eigen::Vector3d>>(hull.vertices), hull.face_count,
      std::make_shared<const std::vector<int>>(hull.faces));
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(0.0, 1.2);
  int clear = 0;
  for (int scene = 0; scene < 20; ++scene) {
    const auto obstacles = DenseScene(rng, 200);
    door.SetObstacles(obstacles);
    for (int k = 0; k < 80; ++k) {
      const SwingDoorState s{angle(rng), 0.0, 0};
      const SwingDoorCollisionReport r = door.Check(s);
      if (r.nearest.distance <= kGjkTol) continue;
      ++clear;
      fcl::Transform3d door_pose = fcl::Transform3d::Identity();
      door_pose.linear() = door.DoorPose(s.angle).linear();
      door_pose.translation() = door.DoorPose(s.angle).translation();
      double best = std::numeric_limits<double>::infinity();
      int nearest = -1;
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const Obstacle& o = obstacles[i];
        std::shared_ptr<fcl::CollisionGeometryd> g;
        if (o.shape == ObstacleShape::kBox) g = std::make_shared<fcl::Boxd>(o.size);
        if (o.shape == ObstacleShape::kSphere) g = std::make_shared<fcl::Sphered>(o.size.x());
        if (o.shape == ObstacleShape::kCylinder)
          g = std::make_shared<fcl::Cylinderd>(o.size.x(), o.size.z());
        fcl::Transform3d t = fcl::Transform3d::Identity();
        t.linear() = o.orientation.toRotationMatrix();
        t.translation() = o.position;
        fcl::DistanceRequestd request;
        request.gjk_solver_type = fcl::GST_INDEP;
        fcl::DistanceResultd result;
        fcl::distance(convex.get(), door_pose, g.get(), t, request, result);
        if (result.min_distance < best) best = result.min_distance, nearest = static_cast<int>(i);
      }
      EXPECT_NEAR(r.nearest.distance, best, kGjkTol);
      // The same obstacle, unless another lies within the tolerance of it.
      if (r.nearest.obstacle != nearest) {
        EXPECT_NEAR(door.scene().Between(0, door.DoorPose(s.angle), nearest).distance,
                    r.nearest.distance, 2 * kGjkTol);
      }
    }
  }
  EXPECT_GT(clear, 60);
}

TEST(PrunedFreeRotation, EqualsTheLeastStopOverEveryObstacle) {
  SwingDoorCollision door = ShippedDoor();
  const auto& p = door.params();
  const Eigen::Vector3d axis = (p.hinge_upper - p.hinge_lower).normalized();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> angle(0.0, 1.2);
  int stopped = 0;
  for (int scene = 0; scene < 30; ++scene) {
    door.SetObstacles(DenseScene(rng, 200));
    for (int k = 0; k < 30; ++k) {
      const double a = angle(rng);
      const int direction = k % 2 == 0 ? 1 : -1;
      const RevoluteSweep sweep{p.hinge_lower, axis, direction, direction > 0 ? 1.2 - a : a};
      const Eigen::Isometry3d pose = door.DoorPose(a);
      double naive = sweep.max_angle;
      for (int i = 0; i < static_cast<int>(door.scene().obstacles().size()); ++i)
        naive = std::min(naive, door.scene().FreeRotationTo(0, pose, sweep, i));
      const double pruned = door.scene().FreeRotation(0, pose, sweep);
      ASSERT_NEAR(pruned, naive, kAngleTol) << "scene " << scene << " pose " << k;
      stopped += naive < sweep.max_angle;
    }
  }
  EXPECT_GT(stopped, 100);
}

TEST(PrunedCheck, ASphereExactlyAtTheOuterClearanceIsInTheZone) {
  // Dyadic numbers so the distance is exact: the plate's outer skin is y = 0, a sphere of radius
  // 0.25 centred at y = -0.375 lies exactly 0.125 m from it, the damping clearance. Many far
  // spheres around it make the pruning run; none of them may hide it.
  SwingDoorCollisionParams p;
  p.hinge_upper = Eigen::Vector3d::UnitZ();
  p.danger.damping_clearance = 0.125;
  p.danger.spring_clearance = 0.0625;
  p.danger.wall_clearance = 0.03125;
  SwingDoorCollision door = std::move(SwingDoorCollision::Create({test::Plate(), {}}, p).value());
  std::vector<Obstacle> set;
  for (std::uint32_t i = 0; i < 50; ++i)
    set.push_back(test::Sphere(i, {0.5, 1.0 + 0.05 * i, 0.5}, 0.25));
  set.push_back(test::Sphere(77, {0.5, -0.375, 0.5}, 0.25));
  door.SetObstacles(set);
  const SwingDoorCollisionReport r = door.Check({0.0, 0.0, 0});
  EXPECT_EQ(r.nearest.distance, 0.125);
  EXPECT_EQ(r.level, DangerLevel::kDamping);
  EXPECT_EQ(r.worst.proximity.id, 77u);
}

}  // namespace
}  // namespace activedoor::collision
