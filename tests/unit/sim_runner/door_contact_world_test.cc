// The plant's contact against obstacles of the shipped door geometry, with the gaps measured
// anew every 1 ms step as sim.scenario does (SwingDoorClearance::GapsWithin): a door flung at
// a wall stops at the wall, never passes through it, and comes to rest pressed against it
// where the contact stiffness says. Bounds come from the contact law and the door's inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "activedoor/sim/door_contact.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/runner/door_clearance.h"
#include "activedoor/sim/swing_door_plant.h"
#include "shipped_door.h"

namespace activedoor::sim {
namespace {

constexpr double kDt = 1e-3;
constexpr double kStiffness = 1e6;  // [N/m] the world's default
constexpr double kDissipation = 0.5;

// The wall of sim/scenarios/d2_1_wall.yaml: parallel to the car, first touched near 0.46 rad.
Obstacle Wall() {
  Obstacle o;
  o.name = "wall";
  o.shape = ObstacleShape::kBox;
  o.center = {1.5, -1.583, 0.9};
  o.size = {5.0, 0.2, 2.5};
  return o;
}

class DoorAgainstWall : public test::ShippedDoor {
 protected:
  void SetUp() override {
    ShippedDoor::SetUp();
    if (HasFatalFailure()) return;
    door_.latch.enabled = false;
    clearance_.emplace(*geometry_, door_, std::vector<Obstacle>{Wall()});
    clearance_->Tabulate(0.3, 0.7);  // where the door moves in these tests
    auto plant = SwingDoorPlant::Create(door_);
    ASSERT_TRUE(plant) << plant.message();
    plant_.emplace(std::move(*plant));
  }

  // One world step: the wall's gap about the current angle, then the plant.
  void Step(double user_torque) {
    const SwingDoorState& s = plant_->state();
    std::vector<DoorContact> contacts;
    for (const ObstacleGap& g :
         clearance_->GapsWithin(s.angle, clearance_->StepReach(s.velocity, kDt))) {
      contacts.push_back({.gap = g.gap, .material = {kStiffness, kDissipation}});
    }
    plant_->Step(kDt, {.user_torque = user_torque, .actuator_command = 0.0}, contacts);
    deepest_ = std::min(deepest_, clearance_->Each(plant_->state().angle)[0].distance);
  }

  std::optional<SwingDoorClearance> clearance_;
  std::optional<SwingDoorPlant> plant_;
  double deepest_ = 0.0;  // [m] most negative gap seen
};

TEST_F(DoorAgainstWall, FlungDoorStopsAtTheWallAndNeverPassesThrough) {
  const double contact = clearance_->FirstContact(0.0, 1.2);
  ASSERT_GT(contact, 0.3);
  ASSERT_LT(contact, 0.6);
  const double speed = 2.0;  // [rad/s] a hard fling
  plant_->Reset({contact - 0.1, speed, false});
  for (int i = 0; i < 3000; ++i) Step(0.0);
  // All kinetic energy into the contact spring: delta = w |slope| sqrt(I / (k slope^2)) =
  // w sqrt(I / k) = 7.6 mm, whatever the lever (door_contact.h). Friction and the gravity of
  // the tilted hinge only take energy before the touch, so 7.6 mm bounds the penetration.
  const double bound = speed * std::sqrt(plant_->Inertia() / kStiffness);
  EXPECT_LT(-deepest_, bound);
  EXPECT_GT(-deepest_, 0.2 * bound) << "the door did reach the wall";
  EXPECT_LT(plant_->state().angle, contact + 0.01) << "it stays in front of the wall";
  EXPECT_EQ(plant_->state().velocity, 0.0) << "and comes to rest";
}

// A user keeps pushing with 30 N m: the door rests against the wall with k delta |slope| =
// the net torque on it, within the static friction band; the gap slope comes from the table.
TEST_F(DoorAgainstWall, DoorPushedOntoTheWallRestsWhereTheStiffnessSays) {
  const double contact = clearance_->FirstContact(0.0, 1.2);
  const double push = 30.0;  // [N m]
  plant_->Reset({contact - 0.05, 0.5, false});
  for (int i = 0; i < 3000; ++i) Step(push);
  const SwingDoorState& s = plant_->state();
  EXPECT_EQ(s.velocity, 0.0);
  const std::vector<ObstacleGap> gaps = clearance_->GapsWithin(s.angle, 0.0);
  ASSERT_EQ(gaps.size(), 1U) << "resting in contact";
  const double lever = std::abs(gaps[0].gap.slope);
  ASSERT_GT(lever, 0.5);
  const SwingDoorModel& m = plant_->model();
  const double net = push + m.SmoothTorque(s.angle, 0.0);
  const double band = m.StaticFriction(s.angle);
  const double delta = -gaps[0].gap.gap;
  EXPECT_GE(delta, (net - band) / (kStiffness * lever));
  EXPECT_LE(delta, (net + band) / (kStiffness * lever));
}

}  // namespace
}  // namespace activedoor::sim
