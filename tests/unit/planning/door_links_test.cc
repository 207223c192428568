// The link boxes of the two-link door against hand-computed poses, the Lipschitz bound that
// certifies motion checks, joint limits that name what is broken, and the checker's clearance
// against a sphere at a known distance.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <numbers>
#include <random>

#include "activedoor/planning/door_validity_checker.h"
#include "door_scene.h"

namespace activedoor::planning {
namespace {

// tld_vrp.yaml: Eo at (0.244, -0.853, 0.1375) in the car, l_A = 0.45, plane x = car -x.
// door_geometry_bmw6.yaml: outline x in [-0.06, 1.36], z in [-0.34, 0.92], skins y -0.03 / 0.15.
TEST(DoorLinks, ClosedTwoLinkDoorBoxSpansTheHullFromTheHinge) {
  const DoorLinks::Boxes boxes = testing::Scenario4().links->At({0.0, 0.0});
  const LinkBox& door = boxes[1];
  EXPECT_NEAR((door.pose.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  const Eigen::Vector3d hinge(0.694, -0.853, 0.1375);
  EXPECT_NEAR((door.pose.translation() - (hinge + Eigen::Vector3d(0.65, 0.06, 0.29))).norm(), 0.0,
              1e-12);
  EXPECT_NEAR((door.half_extents - Eigen::Vector3d(0.71, 0.09, 0.63)).norm(), 0.0, 1e-12);
  const LinkBox& link = boxes[0];  // from Eo to the hinge
  EXPECT_NEAR((link.pose.translation() - Eigen::Vector3d(0.469, -0.853, 0.1375)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(link.half_extents.x(), 0.225, 1e-12);
}

TEST(DoorLinks, ParallelOpenDoorKeepsItsOrientationAndMovesOutByTheLink) {
  const DoorLinks::Boxes closed = testing::Scenario4().links->At({0.0, 0.0});
  const DoorLinks::Boxes open =
      testing::Scenario4().links->At({std::numbers::pi / 2, -std::numbers::pi / 2});
  EXPECT_NEAR((open[1].pose.linear() - closed[1].pose.linear()).norm(), 0.0, 1e-12);
  const Eigen::Vector3d shift = open[1].pose.translation() - closed[1].pose.translation();
  EXPECT_NEAR((shift - Eigen::Vector3d(-0.45, -0.45, 0.0)).norm(), 0.0, 1e-12);
}

TEST(DoorLinks, NoBoxCornerMovesFartherThanTheLipschitzBound) {
  const DoorLinks& links = *testing::Scenario4().links;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u1(0.0, std::numbers::pi / 2);
  std::uniform_real_distribution<double> step(-0.01, 0.01);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d q(u1(rng), -u1(rng));
    const Eigen::Vector2d dq(step(rng), step(rng));
    const DoorLinks::Boxes a = links.At(q);
    const DoorLinks::Boxes b = links.At(q + dq);
    for (int i = 0; i < links.link_count(); ++i) {
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner((c & 1 ? 1 : -1), (c & 2 ? 1 : -1), (c & 4 ? 1 : -1));
        const auto& ba = a[static_cast<std::size_t>(i)];
        const auto& bb = b[static_cast<std::size_t>(i)];
        const Eigen::Vector3d pa = ba.pose * corner.cwiseProduct(ba.half_extents).eval();
        const Eigen::Vector3d pb = bb.pose * corner.cwiseProduct(bb.half_extents).eval();
        worst = std::max(worst, (pb - pa).norm() / dq.norm());
      }
    }
  }
  EXPECT_LE(worst, links.lipschitz());
  EXPECT_GT(worst, 0.8 * links.lipschitz());  // and the bound is not loose
}

TEST(JointLimits, TwoLinkDoorNamesTheBrokenLimit) {
  const JointLimits limits = DefaultJointLimits(sim::TwoDofDoorType::kTwoLink);
  EXPECT_EQ(limits.Violation({0.5, -0.5}), "");
  EXPECT_EQ(limits.Violation({1.45, -1.45}), "");  // exactly parallel open is inside
  EXPECT_NE(limits.Violation({1.7, -0.5}).find("q1 = 1.7 is above its upper limit"),
            std::string::npos);
  EXPECT_NE(limits.Violation({0.3, -0.5}).find("below -q1"), std::string::npos);
  EXPECT_NE(limits.Violation({0.3, 0.1}).find("q2 = 0.1 is above"), std::string::npos);
}

// A sphere 0.10 m outboard of the closed door's outer skin (car y = -0.853 - 0.03).
TEST(DoorValidityChecker, ClearanceOfASphereOutboardOfTheClosedDoorIsItsGap) {
  const auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  const auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  for (const double gap : {0.10, 0.005}) {
    collision::Obstacle sphere;
    sphere.shape = collision::ObstacleShape::kSphere;
    sphere.size = {0.05, 0.0, 0.0};
    sphere.position = {1.2, -0.883 - gap - 0.05, 0.45};
    auto scene = ObstacleScene::Create({sphere});
    ASSERT_TRUE(scene.ok()) << scene.message();
    const DoorValidityChecker checker(
        si, testing::Scenario4().links,
        std::make_shared<const ObstacleScene>(std::move(scene.value())), 0.01);
    EXPECT_NEAR(checker.Clearance({0.0, 0.0}), gap, 1e-5);  // FCL GJK tolerance
    EXPECT_EQ(checker.IsValid({0.0, 0.0}), gap > 0.01) << "gap " << gap;
  }
}

TEST(ObstacleScene, RejectsASphereWithoutRadiusNamingIt) {
  collision::Obstacle sphere;
  sphere.id = 7;
  sphere.shape = collision::ObstacleShape::kSphere;
  auto scene = ObstacleScene::Create({sphere});
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.message().find("obstacle 0 (id 7): a sphere needs a radius > 0"),
            std::string::npos)
      << scene.message();
}

}  // namespace
}  // namespace activedoor::planning
