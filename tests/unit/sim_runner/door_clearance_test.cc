#include "activedoor/sim/runner/door_clearance.h"

#include <gtest/gtest.h>

#include <string>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/swing_door_params.h"
#include "shipped_door.h"

namespace activedoor::sim {
namespace {

Obstacle Sphere(Eigen::Vector3d c, double r) {
  Obstacle o;
  o.shape = ObstacleShape::kSphere;
  o.center = c;
  o.radius = r;
  return o;
}

Obstacle Cylinder(Eigen::Vector3d base_center, double r, double height) {
  Obstacle o;
  o.shape = ObstacleShape::kCylinder;
  o.center = base_center;
  o.radius = r;
  o.height = height;
  return o;
}

// The lamppost of sim/scenarios/d2_2_pillar.yaml.
Obstacle PillarLamppost() { return Cylinder({1.55, -1.55, -0.35}, 0.08, 4.0); }

TEST(SignedDistance, OfEachPrimitiveIsExactOutsideAndNegativeInside) {
  EXPECT_DOUBLE_EQ(SignedDistance(Sphere({0, 0, 0}, 1.0), {3, 0, 0}), 2.0);
  EXPECT_DOUBLE_EQ(SignedDistance(Sphere({0, 0, 0}, 1.0), {0.25, 0, 0}), -0.75);

  Obstacle box;
  box.shape = ObstacleShape::kBox;
  box.size = {2, 2, 2};
  EXPECT_DOUBLE_EQ(SignedDistance(box, {4, 0, 0}), 3.0);
  EXPECT_NEAR(SignedDistance(box, {2, 2, 0}), std::sqrt(2.0), 1e-12);  // to the edge
  EXPECT_DOUBLE_EQ(SignedDistance(box, {0.5, 0, 0}), -0.5);
  box.rotation = OrientedBox::FromRollPitchYaw(0, 0, M_PI / 4);  // the corner now points at +x
  EXPECT_NEAR(SignedDistance(box, {3, 0, 0}), 3 - std::sqrt(2.0), 1e-12);

  const Obstacle post = Cylinder({0, 0, 0}, 0.1, 2.0);
  EXPECT_DOUBLE_EQ(SignedDistance(post, {1.1, 0, 1.0}), 1.0);  // beside it
  EXPECT_DOUBLE_EQ(SignedDistance(post, {0, 0, 3.0}), 1.0);    // above it
  EXPECT_DOUBLE_EQ(SignedDistance(post, {0.05, 0, 1.0}), -0.05);
}

using test::ShippedDoor;

TEST_F(ShippedDoor, LamppostOfThePillarSceneIsFirstTouchedNearItsStatedAngle) {
  // sim/scenarios/d2_2_pillar.yaml: "first contact at phi = 0.58 rad" (plan-view check).
  const Obstacle post = PillarLamppost();
  SwingDoorClearance clearance(*geometry_, door_, {post});
  const double contact = clearance.FirstContact(0.0, 1.2);
  EXPECT_NEAR(contact, 0.58, 0.02);
  EXPECT_GT(clearance.At(contact - 0.05).distance, 0.0);
  EXPECT_LT(clearance.At(contact + 0.05).distance, 0.0);
  // A margin stops the sweep earlier.
  EXPECT_LT(clearance.FirstContact(0.0, 1.2, 0.05), contact);
}

TEST_F(ShippedDoor, SphereTouchingThePanelAwayFromItsEdgesIsFound) {
  // A small ball just outside the middle of the outer skin at phi = 0.4: vertices alone would
  // miss it, the skin's grid must not.
  const Eigen::Vector3d middle = 0.5 * (geometry_->hull_min() + geometry_->hull_max());
  const DoorPose pose = SwingDoorPose(door_, 0.4);
  const Eigen::Vector3d outward = pose.rotation * Eigen::Vector3d(0, -1, 0);
  const Eigen::Vector3d surface = pose.ToCar({middle.x(), geometry_->hull_min().y(), middle.z()});
  SwingDoorClearance clearance(*geometry_, door_, {Sphere(surface + 0.05 * outward, 0.04)});
  EXPECT_NEAR(clearance.At(0.4).distance, 0.01, 0.01);
  EXPECT_LT(clearance.FirstContact(0.0, 1.2), 0.45);
}

TEST_F(ShippedDoor, TabulatedClearanceMatchesTheSweep) {
  const Obstacle post = PillarLamppost();
  SwingDoorClearance swept(*geometry_, door_, {post});
  SwingDoorClearance table(*geometry_, door_, {post});
  table.Tabulate(0.0, 1.2);
  for (double phi = 0.0; phi < 1.2; phi += 0.0137) {
    // Nearest entry of a 1 mrad table: the door moves at most 0.5 mrad * 1.2 m = 0.6 mm.
    EXPECT_NEAR(table.At(phi).distance, swept.At(phi).distance, 1e-3) << phi;
  }
}

// The gap's slope is what the contact's hinge torque uses: it must be dg/dphi of the swept
// clearance, from the table as from a moving obstacle's two sweeps.
TEST_F(ShippedDoor, GapSlopeIsTheDerivativeOfTheClearance) {
  const Obstacle post = PillarLamppost();
  SwingDoorClearance table(*geometry_, door_, {post});
  table.Tabulate(0.0, 1.2);
  Obstacle walking = post;
  walking.velocity = {0.0, -0.1, 0.0};  // moving: never tabulated
  SwingDoorClearance moving(*geometry_, door_, {walking});
  moving.Tabulate(0.0, 1.2);
  for (double phi : {0.3, 0.5, 0.57}) {
    const double h = 0.01;
    const double slope = (table.At(phi + h).distance - table.At(phi - h).distance) / (2 * h);
    for (const SwingDoorClearance* c : {&table, &moving}) {
      const std::vector<ObstacleGap> gaps = c->GapsWithin(phi, 10.0);
      ASSERT_EQ(gaps.size(), 1U);
      EXPECT_NEAR(gaps[0].gap.gap, c->At(phi).distance, 1.5e-3) << phi;
      // Nearest entries 1 mrad apart: 1 mm over 10 mrad of the central difference, 0.1 m/rad.
      EXPECT_NEAR(gaps[0].gap.slope, slope, 0.1) << phi;
      EXPECT_LT(gaps[0].gap.slope, 0.0) << "opening closes the gap";
    }
  }
  EXPECT_TRUE(table.GapsWithin(0.3, 0.01).empty()) << "far from the post at 0.3 rad";
}

TEST_F(ShippedDoor, BodyOfTheShippedGeometryIsClearOfTheSwing) {
  EXPECT_FALSE(FindBodyOverlap(*geometry_, door_, 0.0, door_.end_stop.max_angle));
}

TEST_F(ShippedDoor, BodyBoxInTheDoorsWayIsFound) {
  // The shipped geometry with its sill raised by 10 cm, into the closed door's lower edge.
  const std::string path =
      test::EditedCopy(ACTIVEDOOR_PARAMS_DIR "/door_geometry_bmw6.yaml", "[1.37, -0.68, -0.29]",
                       "[1.37, -0.68, -0.19]", "raised_sill.yaml");
  auto raised = DoorGeometry::Load(path);
  ASSERT_TRUE(raised) << raised.message();
  const auto overlap = FindBodyOverlap(*raised, door_, 0.0, door_.end_stop.max_angle);
  ASSERT_TRUE(overlap);
  EXPECT_EQ(overlap->box, "sill");
  EXPECT_EQ(overlap->angle, 0.0);
}

}  // namespace
}  // namespace activedoor::sim
