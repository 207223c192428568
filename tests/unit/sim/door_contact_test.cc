// Contact of the integrated door with an obstacle (door_contact.h): the spring part stores and
// returns energy, the Hunt-Crossley part only takes it, the deepest penetration follows from
// the impact energy, and a door held against an obstacle rests there without chatter. The
// obstacle is a fixed linear gap g(phi) = slope (phi_contact - phi): a flat face met by a
// point at a 1 m lever. Expected values come from the contact law and the door's inertia.
#include "activedoor/sim/door_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "activedoor/sim/swing_door_plant.h"
#include "sim_test_support.h"

namespace activedoor::sim {
namespace {

constexpr double kDt = 1e-3;
constexpr double kPhiContact = 0.6;  // [rad]
constexpr double kLever = 1.0;       // [m] |slope|
constexpr double kStiffness = 1e6;   // [N/m]
// Relative energy error RK4 may make in a step: the force's slope jumps at first touch, which
// costs RK4 its order there (seen: up to 4e-5 of the impact energy).
constexpr double kIntegrationError = 1e-4;

DoorContact Face(double dissipation) {
  return {.gap = {.angle = kPhiContact, .gap = 0.0, .slope = -kLever},
          .material = {.stiffness = kStiffness, .dissipation = dissipation}};
}

SwingDoorPlant Make(const SwingDoorParams& p) {
  auto plant = SwingDoorPlant::Create(p);
  EXPECT_TRUE(plant) << plant.message();
  return std::move(*plant);
}

double Energy(const SwingDoorPlant& plant, const DoorContact& c) {
  return plant.KineticEnergy() + plant.PotentialEnergy() + c.Potential(plant.state().angle);
}

struct Bounce {
  double energy_before = 0.0;  // [J] as the door touches
  double energy_after = 0.0;   // [J] as it leaves
  double deepest = 0.0;        // [m] largest penetration
  double peak_force = 0.0;     // [N]
  bool energy_rose = false;    // total energy rose in a step by more than kIntegrationError
};

// Sends the conservative door at `speed` towards the face from 5 mrad before it.
Bounce Fling(double speed, double dissipation) {
  SwingDoorPlant plant = Make(test::ConservativeDoor());
  const DoorContact face = Face(dissipation);
  const std::vector<DoorContact> contacts = {face};
  plant.Reset({kPhiContact - 0.005, speed, false});
  Bounce b;
  b.energy_before = Energy(plant, face);
  bool touched = false;
  for (int i = 0; i < 2000; ++i) {
    const double before = Energy(plant, face);
    plant.Step(kDt, {}, contacts);
    const double after = Energy(plant, face);
    if (after > before + kIntegrationError * b.energy_before) b.energy_rose = true;
    const double delta = -face.Gap(plant.state().angle);
    b.deepest = std::max(b.deepest, delta);
    b.peak_force = std::max(b.peak_force, plant.contact_forces()[0]);
    touched = touched || delta > 0;
    if (touched && delta <= 0) break;  // left the face
  }
  b.energy_after = Energy(plant, face);
  return b;
}

TEST(DoorContact, ForceIsZeroUntilTouchAndNeverPulls) {
  const DoorContact c = Face(0.5);
  EXPECT_EQ(c.NormalForce(kPhiContact - 0.01, 2.0), 0.0);
  EXPECT_EQ(c.NormalForce(kPhiContact, 2.0), 0.0) << "no force step at first touch";
  EXPECT_NEAR(c.NormalForce(kPhiContact + 0.001, 0.0), kStiffness * 0.001, 1e-6);
  // Leaving fast: the damping part would pull, the clip keeps F >= 0.
  EXPECT_EQ(c.NormalForce(kPhiContact + 0.001, -10.0), 0.0);
  // The torque pushes the door back out of the face (closing), with the lever of the slope.
  EXPECT_NEAR(c.HingeTorque(kPhiContact + 0.001, 0.0), -kStiffness * 0.001 * kLever, 1e-6);
}

// alpha = 0: a pure spring; the door leaves with the energy it came with (restitution 1),
// up to the RK4 error.
TEST(DoorContact, PureSpringReturnsTheImpactEnergy) {
  const Bounce b = Fling(2.0, 0.0);
  EXPECT_NEAR(b.energy_after, b.energy_before, kIntegrationError * b.energy_before);
}

// Energy never rises, for any dissipation and impact speed: effective restitution <= 1.
TEST(DoorContact, HuntCrossleyDampingOnlyTakesEnergy) {
  for (double alpha : {0.0, 0.2, 0.5, 2.0, 10.0}) {
    for (double speed : {0.3, 1.0, 2.0, 4.0}) {
      const Bounce b = Fling(speed, alpha);
      EXPECT_LE(b.energy_after, b.energy_before * (1 + kIntegrationError)) << alpha << " " << speed;
      // With damping, energy falls in every step: the spring's RK4 error is smaller than what
      // the damper takes. A pure spring (alpha = 0) only keeps it, step errors either way.
      if (alpha > 0) {
        EXPECT_FALSE(b.energy_rose) << "alpha " << alpha << ", " << speed << " rad/s";
        EXPECT_LT(b.energy_after, b.energy_before) << alpha << " " << speed;
      }
    }
  }
}

// Restitution of the linear Hunt-Crossley law depends on alpha v only: m x'' = -k x (1 + alpha
// x') becomes y'' = -y (1 + alpha v y') in y = x / (v sqrt(m / k)), s = t sqrt(k / m); its
// rebound speed at alpha v = 1 is 0.594 of the impact speed (integrated once, finely, apart
// from this code). The door's detent adds or takes < 0.5 % over the 5 mrad of contact.
TEST(DoorContact, RestitutionAtAlphaTimesSpeedOneIsAboutSixTenths) {
  const double speed = 2.0;                    // [rad/s], 2 m/s at the 1 m lever
  const Bounce b = Fling(speed, 1.0 / speed);  // alpha v = 1
  const double restitution = std::sqrt(b.energy_after / b.energy_before);
  EXPECT_NEAR(restitution, 0.594, 0.01);
}

// About the hinge the contact is a spring of k slope^2; at the deepest point all kinetic energy
// is in it: I w^2 / 2 = k slope^2 dphi^2 / 2, so delta = |slope| dphi = w sqrt(I / k),
// whatever the lever. The detent's few N m over the 8 mrad of contact change that by < 1 %.
TEST(DoorContact, DeepestPenetrationFollowsFromTheImpactEnergy) {
  const double speed = 2.0;
  const SwingDoorParams p = test::ConservativeDoor();
  const double expected = speed * std::sqrt(p.inertia / kStiffness);  // 7.6 mm
  const Bounce b = Fling(speed, 0.0);
  EXPECT_NEAR(b.deepest, expected, 0.02 * expected);
  EXPECT_NEAR(b.peak_force, kStiffness * expected, 0.02 * kStiffness * expected);
}

// A door that gravity opens, at rest against the face: it stays, its penetration balances the
// net torque within the friction band, and the step does not chatter (the speed stays 0).
TEST(DoorContact, DoorHeldAgainstAnObstacleByGravityRestsThereWithoutChatter) {
  SwingDoorPlant plant = Make(test::DefaultDoor());
  plant.SetVehicleInclination({.pitch = 0.0, .roll = 10.0 * M_PI / 180.0});
  const SwingDoorModel& m = plant.model();
  const double gravity = m.SmoothTorque(kPhiContact, 0.0);
  const double friction = m.StaticFriction(kPhiContact);
  ASSERT_GT(gravity, friction + 5.0) << "gravity must press the door onto the face";
  const std::vector<DoorContact> contacts = {Face(0.5)};
  plant.Reset({kPhiContact - 0.002, 0.0, false});
  int moving_steps = 0;
  for (int i = 0; i < 3000; ++i) {
    plant.Step(kDt, {}, contacts);
    if (i >= 1000 && plant.state().velocity != 0.0) ++moving_steps;
  }
  EXPECT_EQ(moving_steps, 0) << "still moving after 1 s";
  // k delta |slope| = net torque, within +- static friction; the detent's slope over a few
  // mrad is negligible next to k slope^2 = 1e6 N m/rad.
  const double delta = -contacts[0].Gap(plant.state().angle);
  const double low = (gravity - friction) / (kStiffness * kLever);
  const double high = (gravity + friction) / (kStiffness * kLever);
  EXPECT_GE(delta, low);
  EXPECT_LE(delta, high);
}

}  // namespace
}  // namespace activedoor::sim
