// The per-cycle check of a swing door: danger levels with the speed-dependent margin, phi_obs
// in the direction of motion, the clamping warning, on a flat door whose answers follow from
// plane geometry (hinge = z axis through the origin, opening turns the tip towards -y).
#include "activedoor/collision/swing_door_collision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_shapes.h"

namespace activedoor::collision {
namespace {

using test::Box;
using test::Cylinder;
using test::Plate;
using test::Sphere;

// A 1 m plate with a B-pillar box just behind its closed tip: x in [1.05, 1.15], y in [0, 0.1].
DoorCollisionGeometry PlateWithPillar() {
  return {Plate(),
          {BodyBox{"b_pillar", {1.10, 0.05, 0.5}, {0.05, 0.05, 0.5}, Eigen::Matrix3d::Identity()}}};
}

SwingDoorCollisionParams Params() {
  SwingDoorCollisionParams p;
  p.hinge_lower = Eigen::Vector3d::Zero();
  p.hinge_upper = Eigen::Vector3d::UnitZ();
  p.closed_angle = 0.0;
  p.open_angle = 1.2;
  return p;
}

SwingDoorCollision Make() {
  auto made = SwingDoorCollision::Create(PlateWithPillar(), Params());
  return std::move(made.value());
}

TEST(SwingDoorCollision, RejectsBadParametersByName) {
  SwingDoorCollisionParams p = Params();
  p.open_angle = -0.1;
  auto made = SwingDoorCollision::Create(PlateWithPillar(), p);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.message().find("open_angle"), std::string::npos) << made.message();
}

TEST(SwingDoorCollision, PhiObsAgainstAPillarInTheDirectionOfMotion) {
  // The pillar of CollisionScene.FreeRotationToAPillar: contact at beta - asin(rho / R).
  const double R = 0.7, rho = 0.05, beta = 0.6;
  SwingDoorCollision door = Make();
  door.SetObstacles({Cylinder(4, {R * std::cos(beta), -R * std::sin(beta), 0.5}, rho, 2.0)});
  const double contact = beta - std::asin(rho / R);
  const auto opening = door.Check({0.2, 0.5, 0});
  EXPECT_EQ(opening.direction, 1);
  EXPECT_LE(opening.phi_obs, contact + 1e-7);
  EXPECT_GE(opening.phi_obs, contact - 1e-4);
  // At 0.5 rad/s the remaining angle takes (phi_obs - 0.2) / 0.5 s.
  EXPECT_NEAR(opening.time_to_collision, (opening.phi_obs - 0.2) / 0.5, 1e-12);
  // Closing from 0.2 rad nothing is in the way down to the closed angle.
  const auto closing = door.Check({0.2, -0.5, 0});
  EXPECT_EQ(closing.direction, -1);
  EXPECT_DOUBLE_EQ(closing.phi_obs, 0.0);
  EXPECT_LT(closing.time_to_collision, 0.0);
}

TEST(SwingDoorCollision, DangerLevelFollowsTheStoppingMarginOnlyWhenApproaching) {
  // A wall box whose face is parallel to the closed plate's outer skin, at y = -g with the door
  // closed: gap g to the skin. Opening turns the plate towards it (approaching), closing away.
  // At 1 rad/s the margin is max_lever * 0.063 rad (Eq. 3.9, see danger_levels_test), with
  // max_lever = |(1, 0.02)| = 1.0002 m (the inner-skin tip).
  SwingDoorCollision door = Make();
  const double margin = std::hypot(1.0, 0.02) * 0.063;
  EXPECT_NEAR(door.max_lever(), std::hypot(1.0, 0.02), 1e-12);
  const double g = 0.15 + 0.5 * margin;  // outside the damping zone at rest, inside when moving
  door.SetObstacles({Box(9, {0.5, -g - 0.05, 0.5}, {0.8, 0.1, 0.5})});
  EXPECT_EQ(door.Check({0.0, 0.0, 0}).level, DangerLevel::kNone);
  const auto approaching = door.Check({0.0, 1.0, 0});
  EXPECT_EQ(approaching.level, DangerLevel::kDamping);
  EXPECT_EQ(approaching.worst.proximity.id, 9u);
  EXPECT_EQ(approaching.worst.level, DangerLevel::kDamping);
  EXPECT_NEAR(approaching.worst.margin, margin, 1e-12);
  EXPECT_GT(approaching.worst.closing_speed, 0.0);
  EXPECT_EQ(door.Check({0.0, -1.0, 0}).level, DangerLevel::kNone);
}

TEST(SwingDoorCollision, ObstacleAtTheWallClearanceIsNeverFree) {
  // Obstacles 1 um inside each clearance (GJK answers to ~1e-6 m, so "exactly at" is tested on
  // Classify; here the whole chain): stiff wall at 0.03 m, spring at 0.08 m, and touching.
  SwingDoorCollision door = Make();
  auto level_at = [&](double g) {
    door.SetObstacles({Box(9, {0.5, -g - 0.05, 0.5}, {0.8, 0.1, 0.5})});
    return door.Check({0.0, 0.0, 0});
  };
  EXPECT_EQ(level_at(0.03 - 1e-6).level, DangerLevel::kStiffWall);
  EXPECT_EQ(level_at(0.08 - 1e-6).level, DangerLevel::kRepulsiveSpring);
  EXPECT_EQ(level_at(0.08 + 1e-4).level, DangerLevel::kDamping);
  const auto touching = level_at(-0.01);
  EXPECT_EQ(touching.level, DangerLevel::kCollision);
  EXPECT_NEAR(touching.nearest.distance, -0.01, 1e-3);
  EXPECT_DOUBLE_EQ(touching.phi_obs, 0.0);  // opening would push further in
}

TEST(SwingDoorCollision, FingerAtTheBPillarWarnsWhileClosing) {
  // A 2 cm sphere at (0.95, -0.03, 0.5): 0.08 m from the pillar's front face x = 1.05, so next
  // to the body, and inside the closing sweep (radius 0.95 < 1 m). At 0.25 rad its centre, at
  // bearing atan2(0.03, 0.95) and radius 0.95047, lies 0.95047 sin(0.25 - 0.03157) = 0.20597 m
  // from the outer skin; closing leads with the inner skin 0.02 m behind it, so the gap is
  // 0.20597 - 0.02 - 0.02 (radius) = 0.16597 m. At -0.5 rad/s the margin is 1.0002 (0.013 * 0.5 +
  // 0.25 / 20) = 0.0190 m, so the gap is inside warning (0.2 + m) and outside stop (0.05 + m).
  SwingDoorCollision door = Make();
  door.SetObstacles({Sphere(5, {0.95, -0.03, 0.5}, 0.02)});
  const auto r = door.Check({0.25, -0.5, 0});
  ASSERT_TRUE(r.clamping.has_value());
  EXPECT_EQ(r.clamping->level, ClampingLevel::kWarning);
  EXPECT_EQ(r.clamping->zone, ClampingZone::kClosingEdgeOutside);
  EXPECT_EQ(r.clamping->body_part, "b_pillar");
  EXPECT_EQ(r.clamping->obstacle_id, 5u);
  EXPECT_NEAR(r.clamping->gap, 0.16597, 1e-4);
  // The door point nearest the finger moves at lever * 0.5 rad/s towards it (~0.47 m/s).
  EXPECT_GT(r.clamping->closing_speed, 0.4);
  // Closer, at 0.12 rad: gap 0.95047 sin(0.08843) - 0.04 = 0.0440 m <= 0.05 + 0.019: stop.
  EXPECT_EQ(door.Check({0.12, -0.5, 0}).clamping->level, ClampingLevel::kStop);
  // Opening away from it gives no clamping warning.
  EXPECT_FALSE(door.Check({0.25, 0.5, 0}).clamping.has_value());
}

TEST(SwingDoorCollision, ObjectNextToTheBodyButOutOfTheSweepIsNoClamp) {
  // A sphere beside the pillar beyond the plate's reach: centre radius |(1.10, -0.06)| = 1.1016,
  // minus 0.02 is 1.08 > the longest lever 1.0002, so the closing door never reaches it.
  SwingDoorCollision door = Make();
  door.SetObstacles({Sphere(6, {1.10, -0.06, 0.5}, 0.02)});
  EXPECT_FALSE(door.Check({0.1, -0.5, 0}).clamping.has_value());
}

TEST(SwingDoorCollision, ClampingSkipsANearerObjectTheClosingDoorNeverReaches) {
  // The clamping check tests reach in order of the gap and stops at the first reached object;
  // a nearer object out of reach must not end the search. Next to the body within 0.25 m:
  // the finger of FingerAtTheBPillarWarnsWhileClosing (gap 0.16597 m at 0.25 rad, reached),
  // and a 2 cm sphere over the plate's top face (z = 1) at bearing 0.15, radius 0.95, centre
  // 0.025 m above the face: its centre lies 0.95 sin(0.1) - 0.02 = 0.07484 m off the inner skin
  // plane, so its gap is hypot(0.07484, 0.025) - 0.02 = 0.0589 m (inside the stop gap), but no
  // turn lowers it onto the plate. The alert is the finger's warning.
  SwingDoorCollisionParams params = Params();
  params.clamping.body_proximity = 0.25;
  SwingDoorCollision door =
      std::move(SwingDoorCollision::Create(PlateWithPillar(), params).value());
  door.SetObstacles({Sphere(7, {0.95 * std::cos(0.15), -0.95 * std::sin(0.15), 1.025}, 0.02),
                     Sphere(5, {0.95, -0.03, 0.5}, 0.02)});
  const Eigen::Isometry3d pose = door.DoorPose(0.25);
  ASSERT_NEAR(door.scene().Between(0, pose, 0).distance, 0.0589, 1e-4);
  const auto r = door.Check({0.25, -0.5, 0});
  ASSERT_TRUE(r.clamping.has_value());
  EXPECT_EQ(r.clamping->obstacle_id, 5u);
  EXPECT_EQ(r.clamping->level, ClampingLevel::kWarning);
  EXPECT_NEAR(r.clamping->gap, 0.16597, 1e-4);
}

}  // namespace
}  // namespace activedoor::collision
