// The haptic collision rendering against its equations, and on a rigid door (I phi_ddot =
// tau_hand + tau_render - d phi_dot, the profile's damping d) pushed at a flat obstacle.
#include "activedoor/impedance_control/collision_rendering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace activedoor::impedance_control {
namespace {

constexpr double kDt = 1e-3;
constexpr double kInertia = 14.38;  // [kg m^2] the BMW-like door
constexpr double kDamping = 5.0;    // [N m s/rad] default profile's synthetic damping
constexpr double kLimit = 50.0;     // [N m]
constexpr double kLever = 1.0;      // [m] hinge to the door's nearest point

// A door point at kLever from a vertical hinge through the origin; the door opens by turning
// -phi about +z, towards -y, where a flat obstacle y = -kWallY faces it (normal +y).
constexpr double kWallY = 0.3;

Eigen::Vector3d Point(double phi) {
  return kLever * Eigen::Vector3d(std::cos(phi), -std::sin(phi), 0.0);
}

ObstacleProximity Near(double phi, AvoidanceZone zone = AvoidanceZone::kNone) {
  ObstacleProximity o;
  o.zone = zone;
  o.distance = kWallY - kLever * std::sin(phi);
  o.normal = Eigen::Vector3d::UnitY();
  o.jacobian = RevolutePointJacobian(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), Point(phi));
  return o;
}

// The angle at which the gap is `gap` [m], and the lever of the normal force there [m].
double AngleAtGap(double gap) { return std::asin((kWallY - gap) / kLever); }
double NormalLever(double phi) { return kLever * std::cos(phi); }

TEST(RevolutePointJacobian, IsThePointsVelocityPerUnitOpeningRate) {
  const double phi = 0.4;
  const double h = 1e-6;
  const Eigen::Vector3d numeric = (Point(phi + h) - Point(phi - h)) / (2 * h);
  const Eigen::Vector3d j =
      RevolutePointJacobian(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), Point(phi));
  EXPECT_LT((j - numeric).norm(), 1e-8);
}

TEST(JointTorques, IsJacobianTransposeTimesForceForEachLinkOfATwoLinkDoor) {
  // Two revolute joints about z, links 0.45 m and 0.6 m, both at 0: the tip at (1.05, 0, 0).
  Eigen::Matrix3Xd j(3, 2);
  j.col(0) = RevolutePointJacobian({0, 0, 0}, Eigen::Vector3d::UnitZ(), {1.05, 0, 0}, 1.0);
  j.col(1) = RevolutePointJacobian({0.45, 0, 0}, Eigen::Vector3d::UnitZ(), {1.05, 0, 0}, 1.0);
  const Eigen::VectorXd tau = JointTorques(j, Eigen::Vector3d(0, -10, 0));  // 10 N along -y
  ASSERT_EQ(tau.size(), 2);
  EXPECT_NEAR(tau(0), -10 * 1.05, 1e-12);  // F times each joint's lever
  EXPECT_NEAR(tau(1), -10 * 0.60, 1e-12);
}

TEST(CollisionRendering, SpringTorqueIsStiffnessTimesDepthTimesLever) {
  const CollisionRendering r{CollisionRenderingParams{}};
  const CollisionRenderingParams& p = r.params();
  const double depth = 0.02;  // into the spring zone, outside the wall
  const double phi = AngleAtGap(p.spring_clearance - depth);
  // At rest with a push far above the spring: the spring is not cut by the bound.
  const double tau = r.Torque(Near(phi), 0.0, 1e3, 1e3);
  EXPECT_NEAR(tau, -p.spring_stiffness * depth * NormalLever(phi), 1e-9);
  EXPECT_NEAR(tau, -500.0 * 0.02 * NormalLever(phi), 1e-9);  // 10 N at ~0.95 m
}

TEST(CollisionRendering, WallAddsItsStiffnessInsideTheWallClearance) {
  const CollisionRendering r{CollisionRenderingParams{}};
  const CollisionRenderingParams& p = r.params();
  const double into = 0.001;  // 1 mm into the wall
  const double phi = AngleAtGap(p.wall_clearance - into);
  const double tau = r.Torque(Near(phi), 0.0, 1e3, 1e3);
  const double force = p.spring_stiffness * (p.spring_clearance - p.wall_clearance + into) +
                       p.wall_stiffness * into;  // 25.5 N + 20 N
  EXPECT_NEAR(tau, -force * NormalLever(phi), 1e-9);
}

TEST(CollisionRendering, DampingActsOnlyAgainstAnApproach) {
  const CollisionRendering r{CollisionRenderingParams{}};
  const CollisionRenderingParams& p = r.params();
  const double phi = AngleAtGap(0.12);  // damping zone only
  const double l = NormalLever(phi);
  EXPECT_NEAR(r.Torque(Near(phi), 0.2, 0.0, 1e3), -p.zone_damping * l * l * 0.2, 1e-9);
  EXPECT_EQ(r.Torque(Near(phi), -0.2, 0.0, 1e3), 0.0);             // moving away: free
  EXPECT_EQ(r.Torque(Near(phi), 0.0, 0.0, 1e3), 0.0);              // at rest: nothing moves it
  EXPECT_EQ(r.Torque(Near(AngleAtGap(0.2)), 0.2, 0.0, 1e3), 0.0);  // outside every zone
}

TEST(CollisionRendering, ReportedZoneSwitchesItsDampingOnBeforeTheClearance) {
  // The collision check widens its zones by the stopping margin: its zone counts too.
  const CollisionRendering r{CollisionRenderingParams{}};
  const double phi = AngleAtGap(0.2);
  EXPECT_LT(r.Torque(Near(phi, AvoidanceZone::kDamping), 0.2, 0.0, 1e3), 0.0);
  // ... but no spring without depth into the spring clearance.
  EXPECT_EQ(r.Torque(Near(phi, AvoidanceZone::kRepulsiveSpring), 0.0, 1e3, 1e3), 0.0);
}

TEST(CollisionRendering, AtRestTheSpringAndWallHoldThePushAndNoMore) {
  const CollisionRendering r{CollisionRenderingParams{}};
  const double phi = AngleAtGap(0.01);                 // in the wall: 35 N + 400 N unbounded
  EXPECT_EQ(r.Torque(Near(phi), 0.0, 0.0, 1e3), 0.0);  // released: nothing
  EXPECT_NEAR(r.Torque(Near(phi), 0.0, 10.0, 1e3), -10.0, 1e-9);  // holds a 10 N m push
  EXPECT_EQ(r.Torque(Near(phi), 0.0, -10.0, 1e3), 0.0);           // pulled away: nothing
  // Moving away faster than at rest: nothing, whatever the hand estimate says.
  EXPECT_EQ(r.Torque(Near(phi), -0.05, 10.0, 1e3), 0.0);
}

TEST(CollisionRendering, StaysWithinTheTorqueLimit) {
  const CollisionRendering r{CollisionRenderingParams{}};
  const double phi = AngleAtGap(-0.01);  // penetrating, fast
  EXPECT_NEAR(r.Torque(Near(phi, AvoidanceZone::kContact), 2.0, 0.0, kLimit), -kLimit, 1e-9);
}

TEST(CollisionRendering, UnknownSurroundingsDampEveryMotionAndMoveNothing) {
  const CollisionRendering r{CollisionRenderingParams{}};
  ObstacleProximity unknown;
  unknown.zone = AvoidanceZone::kUnknown;
  const double b = r.params().unknown_damping;
  EXPECT_NEAR(r.Torque(unknown, 0.2, 0.0, 1e3), -b * 0.2, 1e-12);
  EXPECT_NEAR(r.Torque(unknown, -0.2, 0.0, 1e3), b * 0.2, 1e-12);
  EXPECT_EQ(r.Torque(unknown, 0.0, 30.0, 1e3), 0.0);
}

TEST(CollisionRendering, DisabledRendersNothing) {
  CollisionRenderingParams p;
  p.enabled = false;
  const CollisionRendering r{p};
  EXPECT_EQ(r.Torque(Near(AngleAtGap(0.01)), 1.0, 0.0, 1e3), 0.0);
}

TEST(CollisionRendering, BadParametersAreNamedWithTheirRule) {
  CollisionRenderingParams p;
  p.spring_clearance = p.wall_clearance;
  EXPECT_NE(CheckCollisionRenderingParams(p).find("collision_spring_clearance"), std::string::npos);
  p = {};
  p.wall_stiffness = 0.0;
  EXPECT_NE(CheckCollisionRenderingParams(p).find("collision_wall_stiffness"), std::string::npos);
  p = {};
  p.zone_damping = -1.0;
  EXPECT_NE(CheckCollisionRenderingParams(p).find("collision_zone_damping"), std::string::npos);
  EXPECT_EQ(CheckCollisionRenderingParams({}), "");
}

// The rigid door under a hand torque, the rendering, and the profile's damping; the hand
// estimate is the hand one cycle late, as the observer's would be.
struct Door {
  CollisionRendering rendering{CollisionRenderingParams{}};
  double phi = 0.0;
  double v = 0.0;
  double previous_hand = 0.0;
  double min_gap = 1e9;
  double peak_torque = 0.0;  // [N m] the largest rendered torque against opening

  Door(double gap, double speed) : phi(AngleAtGap(gap)), v(speed) {}

  void Step(double hand) {
    const double tau = rendering.Torque(Near(phi), v, previous_hand, kLimit);
    peak_torque = std::max(peak_torque, -tau);
    v += kDt * (hand + tau - kDamping * v) / kInertia;
    phi += kDt * v;
    previous_hand = hand;
    min_gap = std::min(min_gap, Near(phi).distance);
  }
};

TEST(CollisionRendering, WallHoldsAPushWithinTwiceTheDeflectionItsStiffnessPredicts) {
  const CollisionRenderingParams p;
  const double hand = 40.0;  // [N m] a firm push (36 N at the outer handle), below the limit
  Door door(p.wall_clearance, 0.0);  // at rest at the wall's edge
  const double edge = door.phi;
  for (int i = 0; i < 4000; ++i) door.Step(hand);
  EXPECT_LT(std::abs(door.v), 1e-3);
  // Static: hand = preload + K x, with the spring's preload at the edge and K the spring and
  // wall stiffness on the normal's lever. A step of force on a damped spring from rest
  // overshoots to at most twice that; the bound keeps the door where it stopped.
  const double l = NormalLever(edge);
  const double k = (p.spring_stiffness + p.wall_stiffness) * l * l;  // [N m/rad]
  const double preload = p.spring_stiffness * (p.spring_clearance - p.wall_clearance) * l;
  const double static_into = (hand - preload) / k;  // [rad] 0.9 mrad
  ASSERT_GT(static_into, 0.0);
  const double into = door.phi - edge;
  EXPECT_GE(into, 0.98 * static_into);
  EXPECT_LE(into, 2.0 * static_into);
  EXPECT_GT(door.min_gap, 0.0);  // no contact
}

TEST(CollisionRendering, FlungDoorStopsWithinTheDistanceTheZonesStoreItsEnergyIn) {
  const CollisionRenderingParams p;
  const double v0 = 0.5;  // [rad/s], let go in the damping zone
  Door door(0.12, v0);
  for (int i = 0; i < 3000; ++i) door.Step(0.0);
  // Without counting any damping, the kinetic energy 1/2 I v0^2 must go into the spring and
  // the wall, each limited to the torque limit: the gap where their work reaches it bounds
  // how close the door comes.
  const double energy = 0.5 * kInertia * v0 * v0;
  double work = 0.0;
  double bound_gap = 0.12;
  for (double gap = 0.12; gap > -0.05 && work < energy; gap -= 1e-6) {
    const double phi = AngleAtGap(gap);
    const double force = p.spring_stiffness * std::max(0.0, p.spring_clearance - gap) +
                         p.wall_stiffness * std::max(0.0, p.wall_clearance - gap);
    work += std::min(force * NormalLever(phi), kLimit) * (AngleAtGap(gap - 1e-6) - phi);
    bound_gap = gap;
  }
  EXPECT_GE(door.min_gap, bound_gap);
  EXPECT_GT(door.min_gap, 0.0);  // 3.6 J stopped before contact
  EXPECT_LE(door.peak_torque, kLimit + 1e-9);
}

TEST(CollisionRendering, ReleasedDoorAtTheWallIsNotPushedAway) {
  Door door(CollisionRenderingParams{}.wall_clearance, 0.0);
  const double hand = 40.0;
  for (int i = 0; i < 4000; ++i) door.Step(hand);
  const double held = door.phi;
  double lowest = held;
  for (int i = 0; i < 3000; ++i) {
    door.Step(0.0);
    lowest = std::min(lowest, door.phi);
  }
  // The hand estimate is one cycle late: for one cycle the wall still holds `hand`, giving the
  // door at most hand dt / I, which the profile's damping stops within I v / d = hand dt / d.
  const double tolerance = hand * kDt / kDamping;  // 8 mrad
  EXPECT_GE(lowest, held - tolerance);
  EXPECT_GT(held - AngleAtGap(CollisionRenderingParams{}.spring_clearance), 3 * tolerance)
      << "the door must rest deep enough in the zone for an unbounded spring to show";
}

}  // namespace
}  // namespace activedoor::impedance_control
