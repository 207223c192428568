// Distances, nearest points, penetration and free rotation of the scene against cases whose
// answer follows from elementary geometry (derivations in the comments).
#include "activedoor/collision/collision_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_shapes.h"

namespace activedoor::collision {
namespace {

using test::Box;
using test::Cylinder;
using test::Plate;

// FCL's GJK stops within its distance tolerance of 1e-6 m; 1e-5 leaves room for rounding.
constexpr double kDistanceTol = 1e-5;

ConvexHull UnitCube() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  return ExtrudedHull(p).value();
}

TEST(ExtrudedHull, PrismOfTheOutlineHullWithOutwardFaces) {
  const ConvexHull hull = UnitCube();
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.face_count, 6);
  // Every face's normal (Newell) points away from the centre (0.5, 0.5, 0.5).
  std::size_t at = 0;
  for (int f = 0; f < hull.face_count; ++f) {
    const int n = hull.faces[at];
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d& a = hull.vertices[hull.faces[at + 1 + i]];
      const Eigen::Vector3d& b = hull.vertices[hull.faces[at + 1 + (i + 1) % n]];
      normal += a.cross(b);
      centre += a / n;
    }
    EXPECT_GT(normal.dot(centre - Eigen::Vector3d::Constant(0.5)), 0.0) << "face " << f;
    at += 1 + n;
  }
}

TEST(ExtrudedHull, RejectsADegenerateOutline) {
  EXPECT_FALSE(ExtrudedHull({{0, 0, 0}, {1, 0, 0}, {2, 1, 0}}).ok());  // all at z = 0: a line
  EXPECT_FALSE(ExtrudedHull({}).ok());
}

TEST(CollisionScene, BoxBoxDistanceAndNearestPoints) {
  CollisionScene scene({UnitCube()});
  // Cube [0,1]^3; a unit box centred at x = 2.5: faces x = 1 and x = 2 are 1.0 apart.
  // A second box of edge 1 turned 45 deg about z, centred at (3.5, 0.5, 0.5): its nearest edge
  // lies half a face diagonal, sqrt(2)/2, before the centre: gap 3.5 - 0.7071 - 1 = 1.7929.
  scene.SetObstacles(
      {Box(7, {2.5, 0.5, 0.5}, {1, 1, 1}), Box(8, {3.5, 0.5, 0.5}, {1, 1, 1}, M_PI / 4)});
  const Proximity a = scene.Between(0, Eigen::Isometry3d::Identity(), 0);
  EXPECT_EQ(a.id, 7u);
  EXPECT_NEAR(a.distance, 1.0, kDistanceTol);
  EXPECT_NEAR(a.point_door.x(), 1.0, kDistanceTol);
  EXPECT_NEAR(a.point_obstacle.x(), 2.0, kDistanceTol);
  const Proximity b = scene.Between(0, Eigen::Isometry3d::Identity(), 1);
  EXPECT_NEAR(b.distance, 3.5 - std::sqrt(0.5) - 1.0, kDistanceTol);
  EXPECT_NEAR(b.point_obstacle.x(), 3.5 - std::sqrt(0.5), kDistanceTol);
  EXPECT_NEAR(b.point_obstacle.y(), 0.5, kDistanceTol);

  // The broad phase finds the same: within 1.5 m only the first box, the nearest is the first.
  const auto near = scene.Near(0, Eigen::Isometry3d::Identity(), 1.5);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].id, 7u);
  EXPECT_EQ(scene.Nearest(0, Eigen::Isometry3d::Identity()).id, 7u);
  // And after the set moves by 0.5 m in x (same ids and sizes: the tree is refitted).
  scene.SetObstacles(
      {Box(7, {3.0, 0.5, 0.5}, {1, 1, 1}), Box(8, {3.5, 0.5, 0.5}, {1, 1, 1}, M_PI / 4)});
  EXPECT_NEAR(scene.Nearest(0, Eigen::Isometry3d::Identity()).distance, 1.5, kDistanceTol);
}

TEST(CollisionScene, PenetrationDepthOfOverlappingBoxes) {
  CollisionScene scene({UnitCube()});
  // A unit box centred at x = 1.4 overlaps the cube over x in [0.9, 1]: depth 0.1 along x.
  scene.SetObstacles({Box(1, {1.4, 0.5, 0.5}, {1, 1, 1})});
  const Proximity p = scene.Between(0, Eigen::Isometry3d::Identity(), 0);
  // EPA's tolerance (libccd, 1e-4) bounds how exactly the depth comes out.
  EXPECT_NEAR(p.distance, -0.1, 1e-3);
}

TEST(CollisionScene, APostSliceInsideTheDoorIsNoDeeperThanItsBoundingSphere) {
  // A plate 0.18 m thick (y in [0, 0.18]) with a post slice of radius 0.07 and height 0.02
  // centred in it at x = 0.8: the least push-out is along y, 0.09 + 0.07 = 0.16 m (along x it
  // would be 0.27 m, the depth libccd's MPR reports along the line of centres). The slice lies
  // in its bounding sphere of radius |(0.07, 0.01)|, whose depth is 0.09 + 0.0707 m: the answer.
  CollisionScene scene({Plate(1.0, 1.0, 0.18)});
  scene.SetObstacles({Cylinder(5, {0.8, 0.09, 0.5}, 0.07, 0.02)});
  const Proximity p = scene.Between(0, Eigen::Isometry3d::Identity(), 0);
  EXPECT_NEAR(p.distance, -(0.09 + std::hypot(0.07, 0.01)), 1e-9);
  EXPECT_LE(p.distance, -0.16);  // never shallower than the least depth
}

TEST(CollisionScene, DoorHullToCylinderDistance) {
  // The shipped BMW 6 door: its rear edge is the outline point (1.36, 0.10) (x, z), both skins
  // y in [-0.03, 0.15]. A vertical pillar of radius 0.05 at (1.60, 0.06, 0.10) faces that edge
  // across x: gap 1.60 - 1.36 - 0.05 = 0.19 m, the door's nearest point at x = 1.36.
  auto geometry = LoadDoorCollisionGeometry(ACTIVEDOOR_SIM_PARAMS_DIR "/door_geometry_bmw6.yaml");
  ASSERT_TRUE(geometry.ok()) << geometry.message();
  CollisionScene scene({geometry->hull});
  scene.SetObstacles({Cylinder(3, {1.60, 0.06, 0.10}, 0.05, 0.4)});
  const Proximity p = scene.Between(0, Eigen::Isometry3d::Identity(), 0);
  EXPECT_NEAR(p.distance, 0.19, kDistanceTol);
  EXPECT_NEAR(p.point_door.x(), 1.36, kDistanceTol);
  EXPECT_NEAR(p.point_obstacle.x(), 1.55, kDistanceTol);
  EXPECT_EQ(geometry->body.size(), 10u);
}

TEST(CollisionScene, SphereClosedFormAgreesWithGjk) {
  // Spheres take a closed form instead of GJK. A sphere's distance is that of its centre minus
  // its radius, and a 1 um box at the centre goes through FCL's GJK: both must agree within
  // GJK's tolerance plus the box's half diagonal (0.9 um), at random spots around the shipped
  // door turned to 0.7 rad (seed 3).
  auto geometry = LoadDoorCollisionGeometry(ACTIVEDOOR_SIM_PARAMS_DIR "/door_geometry_bmw6.yaml");
  ASSERT_TRUE(geometry.ok());
  CollisionScene scene({geometry->hull});
  std::vector<Obstacle> set;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.4, 1.8), y(-0.6, 0.6), z(-0.6, 1.2);
  for (std::uint32_t i = 0; i < 200; i += 2) {
    const Eigen::Vector3d c(x(rng), y(rng), z(rng));
    set.push_back(test::Sphere(i, c, 0.05));
    set.push_back(Box(i + 1, c, Eigen::Vector3d::Constant(1e-6)));
  }
  scene.SetObstacles(set);
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitZ()));
  int outside = 0;
  for (int i = 0; i < 200; i += 2) {
    const Proximity point = scene.Between(0, pose, i + 1);
    if (point.distance <= 1e-4) continue;  // centre inside: GJK has no distance to compare
    ++outside;
    const Proximity sphere = scene.Between(0, pose, i);
    EXPECT_NEAR(sphere.distance, point.distance - 0.05, 2e-6) << "sphere " << i;
    EXPECT_LT((sphere.point_door - point.point_door).norm(), 1e-4) << "sphere " << i;
  }
  EXPECT_GT(outside, 50);  // most centres lie outside the door (94 of 100 for this seed)
}

TEST(CollisionScene, SphereClosedFormAgreesWithGjkOnAHullThatIsNoPrism) {
  // Prisms (the door, the body boxes) take the cross-section's closed form; any other hull the
  // face-by-face one. A square pyramid (base [0,1]^2 at z = 0, apex (0.5, 0.5, 1)) against the
  // same comparison as SphereClosedFormAgreesWithGjk (seed 5).
  ConvexHull pyramid;
  pyramid.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  pyramid.faces = {4, 0, 3, 2, 1, 3, 0, 1, 4, 3, 1, 2, 4, 3, 2, 3, 4, 3, 3, 0, 4};
  pyramid.face_count = 5;
  CollisionScene scene({pyramid});
  std::vector<Obstacle> set;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.8, 1.8);
  for (std::uint32_t i = 0; i < 200; i += 2) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    set.push_back(test::Sphere(i, c, 0.05));
    set.push_back(Box(i + 1, c, Eigen::Vector3d::Constant(1e-6)));
  }
  scene.SetObstacles(set);
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int outside = 0;
  for (int i = 0; i < 200; i += 2) {
    const Proximity point = scene.Between(0, pose, i + 1);
    if (point.distance <= 1e-4) continue;
    ++outside;
    const Proximity sphere = scene.Between(0, pose, i);
    EXPECT_NEAR(sphere.distance, point.distance - 0.05, 2e-6) << "sphere " << i;
    EXPECT_LT((sphere.point_door - point.point_door).norm(), 1e-4) << "sphere " << i;
  }
  EXPECT_GT(outside, 50);
}

// The plate turns about the z axis through the origin; opening (direction +1) by phi takes a
// door point (x, y) to (x cos phi + y sin phi, -x sin phi + y cos phi).
RevoluteSweep Opening(double max_angle, int direction = 1) {
  return {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), direction, max_angle};
}

// The answer is certified free, so it may fall short of the exact angle but never pass it: by
// at most the plane slack 1e-5 m over the lever (>= 0.5 m here), 2e-5 rad, plus the GJK
// tolerance; beyond it only by rounding.
void ExpectConservative(double got, double exact) {
  EXPECT_LE(got, exact + 1e-7);
  EXPECT_GE(got, exact - 1e-4);
}

TEST(CollisionScene, FreeRotationToAPillar) {
  // A pillar of radius rho = 0.05 whose axis stands R = 0.7 from the hinge at bearing beta =
  // 0.6 rad on the opening side: centre (R cos beta, -R sin beta). The plate's leading outer
  // skin is the line through the hinge at angle phi; it touches the pillar when the centre's
  // distance to that line, R sin(beta - phi), equals rho: phi = beta - asin(rho / R) =
  // 0.52851 rad (the touching point lies R cos(beta - phi) = 0.698 m out, on the 1 m plate).
  const double R = 0.7, rho = 0.05, beta = 0.6;
  CollisionScene scene({Plate()});
  scene.SetObstacles({Cylinder(1, {R * std::cos(beta), -R * std::sin(beta), 0.5}, rho, 2.0)});
  const double got = scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.5));
  ExpectConservative(got, beta - std::asin(rho / R));
  // With a clearance c the line must stay rho + c from the centre: phi = beta - asin((rho+c)/R).
  const double with_clearance =
      scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.5), 0.03);
  ExpectConservative(with_clearance, beta - std::asin((rho + 0.03) / R));
}

TEST(CollisionScene, FreeRotationToAWall) {
  // A wall parallel to the hinge axis with its face at y = -D, D = 0.5: the plate's outer tip
  // (L, 0) reaches y = -L sin phi = -D first, at phi = asin(D / L) = pi / 6 for L = 1.
  CollisionScene scene({Plate()});
  scene.SetObstacles({Box(1, {0.5, -0.5 - 0.1, 0.5}, {3.0, 0.2, 3.0})});
  const double got = scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.5));
  ExpectConservative(got, M_PI / 6);
}

TEST(CollisionScene, ObstacleBehindTheMotionDoesNotLimitIt) {
  // The pillar of FreeRotationToAPillar, the door already past it at 0.75 rad and opening on:
  // the inner skin is R sin(0.15) - 0.02 = 0.085 m from the pillar's axis and moving away, so
  // the whole remaining range (0.5 rad) is free. Closing from there, the inner skin (y = 0.02)
  // meets the pillar when R sin(phi - beta) - 0.02 = rho: phi = beta + asin(0.07 / R).
  const double R = 0.7, rho = 0.05, beta = 0.6;
  CollisionScene scene({Plate()});
  scene.SetObstacles({Cylinder(1, {R * std::cos(beta), -R * std::sin(beta), 0.5}, rho, 2.0)});
  const Eigen::Isometry3d at(Eigen::AngleAxisd(-0.75, Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(scene.FreeRotation(0, at, Opening(0.5)), 0.5);
  const double closing = scene.FreeRotation(0, at, Opening(0.75, -1));
  ExpectConservative(closing, 0.75 - (beta + std::asin(0.07 / R)));
}

TEST(CollisionScene, AlreadyTouchingGivesNoFreeRotation) {
  CollisionScene scene({Plate()});
  scene.SetObstacles({Box(1, {0.5, -0.05, 0.5}, {0.2, 0.2, 0.2})});  // overlaps the plate
  EXPECT_EQ(scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.0)), 0.0);
}

// The free rotation skips an obstacle whose bounding sphere, grown by the inflation and the
// clearance, lies beyond the link's extent along the axis or beyond its longest lever (a turn
// about the axis keeps both). These put an obstacle just inside each bound, so each is reached
// only through the inflation and the clearance: a bound that forgot either, or took another
// link's extent, would let the door turn through it.
constexpr double kInflation = 0.02, kClearance = 0.03;

TEST(CollisionScene, FreeRotationReachesASphereJustInsideTheAxialExtent) {
  // A sphere of radius r = 0.05 (0.07 inflated) over the plate's top face z = 1, its centre at
  // z = 1 + r' + c - eps: the points within c of it reach eps below z = 1, where they form a
  // disc of radius rho = sqrt((r' + c)^2 - (r' + c - eps)^2) about the centre's foot. That disc
  // sits R = 0.7 from the hinge at bearing beta = 0.6, so the plate's leading skin meets it as
  // it meets the pillar of FreeRotationToAPillar: phi = beta - asin(rho / R).
  const double r = 0.05, grown = r + kInflation + kClearance, eps = 0.005, R = 0.7, beta = 0.6;
  const double rho = std::sqrt(grown * grown - (grown - eps) * (grown - eps));
  CollisionScene scene({Plate()}, kInflation);
  scene.SetObstacles(
      {test::Sphere(1, {R * std::cos(beta), -R * std::sin(beta), 1.0 + grown - eps}, r)});
  const double got = scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.5), kClearance);
  ExpectConservative(got, beta - std::asin(rho / R));
}

TEST(CollisionScene, FreeRotationTakesTheQueriedLinksExtent) {
  // Two links: the 1 m plate and a 2 m tall one. A sphere (0.07 m inflated) centred at z = 1.5
  // lies far above the first (1.5 - 0.07 - c > 1) but in the sweep of the second, whose skin
  // meets it where it meets a pillar of that radius: phi = beta - asin((r' + c) / R).
  const double r = 0.05, R = 0.7, beta = 0.6;
  CollisionScene scene({Plate(), Plate(1.0, 2.0)}, kInflation);
  scene.SetObstacles({test::Sphere(1, {R * std::cos(beta), -R * std::sin(beta), 1.5}, r)});
  const Eigen::Isometry3d closed = Eigen::Isometry3d::Identity();
  EXPECT_DOUBLE_EQ(scene.FreeRotation(0, closed, Opening(1.5), kClearance), 1.5);
  ExpectConservative(scene.FreeRotation(1, closed, Opening(1.5), kClearance),
                     beta - std::asin((r + kInflation + kClearance) / R));
  EXPECT_TRUE(std::isinf(scene.FreeRotationTo(0, closed, Opening(1.5), 0, kClearance)));
  ExpectConservative(scene.FreeRotationTo(1, closed, Opening(1.5), 0, kClearance),
                     beta - std::asin((r + kInflation + kClearance) / R));
}

TEST(CollisionScene, FreeRotationReachesASphereJustInsideTheLongestLever) {
  // The plate's longest lever is its inner tip, |(1, 0.02)| = 1.0002 m. A sphere (0.07 m
  // inflated) at height 0.5 whose centre lies lever + r' + c - eps from the axis, at bearing
  // 0.5, comes within c of the tip's circle only by eps. The tip is then the only part that
  // reaches it; it does before the bearing (where its circle passes nearest the centre), and
  // past the answer the door is within the clearance.
  const double r = 0.05, eps = 0.002, beta = 0.5;
  const double lever = std::hypot(1.0, 0.02);
  const double centre = lever + r + kInflation + kClearance - eps;
  CollisionScene scene({Plate()}, kInflation);
  scene.SetObstacles(
      {test::Sphere(1, {centre * std::cos(beta), -centre * std::sin(beta), 0.5}, r)});
  const Eigen::Isometry3d closed = Eigen::Isometry3d::Identity();
  const double got = scene.FreeRotation(0, closed, Opening(1.5), kClearance);
  ASSERT_LT(got, beta);
  EXPECT_GT(got, beta - 0.1);
  auto turned = [](double phi) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(-phi, Eigen::Vector3d::UnitZ()));
  };
  EXPECT_GE(scene.Between(0, turned(got), 0).distance, kClearance - kDistanceTol);
  // A certified answer falls short by at most 1e-4 rad (ExpectConservative); 2e-4 past it the
  // door has come within the clearance.
  EXPECT_LT(scene.Between(0, turned(got + 2e-4), 0).distance, kClearance);
}

TEST(CollisionScene, FreeRotationFindsTheStopBehindManyObstaclesThatDoNotStopIt) {
  // Candidates are advanced in the order of their angle bound, not of their distance: a ring of
  // spheres behind the opening plate (nearer than the pillar, never reached) must not hide the
  // pillar of FreeRotationToAPillar, nor change its answer.
  const double R = 0.7, rho = 0.05, beta = 0.6;
  CollisionScene scene({Plate()});
  std::vector<Obstacle> set;
  for (std::uint32_t i = 0; i < 40; ++i)  // on the closing side (y > 0.02), 5 cm behind
    set.push_back(test::Sphere(i, {0.025 * i, 0.02 + 0.05 + 0.03, 0.5}, 0.03));
  set.push_back(Cylinder(99, {R * std::cos(beta), -R * std::sin(beta), 0.5}, rho, 2.0));
  scene.SetObstacles(set);
  ExpectConservative(scene.FreeRotation(0, Eigen::Isometry3d::Identity(), Opening(1.5)),
                     beta - std::asin(rho / R));
}

}  // namespace
}  // namespace activedoor::collision
