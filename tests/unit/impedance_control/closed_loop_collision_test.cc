// The haptic collision rendering in the closed loop with the detailed plant (closed_loop.h): a
// flat obstacle ahead of a door point 1 m from the hinge, the gap known every cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "closed_loop.h"

namespace activedoor::impedance_control::testing {
namespace {

constexpr double kLever = 1.0;      // [m]
constexpr double kWallAngle = 0.7;  // [rad] where the gap is the wall clearance (phi_obs)

double Gap(double phi) {
  const double c_w = CollisionRenderingParams{}.wall_clearance;
  return std::sin(kWallAngle) * kLever + c_w - kLever * std::sin(phi);
}

ObstacleProximity Flat(double phi) {
  ObstacleProximity o;
  o.distance = Gap(phi);
  o.normal = Eigen::Vector3d::UnitY();
  o.jacobian = RevolutePointJacobian(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                     kLever * Eigen::Vector3d(std::cos(phi), -std::sin(phi), 0));
  return o;
}

struct PushResult {
  double min_gap = 1e9;
  double held = 0.0;    // [rad] angle when the hand lets go
  double lowest = 1e9;  // [rad] smallest angle after that
};

PushResult PushThenRelease(bool rendering, double hand) {
  ImpedanceControllerParams p;
  p.collision.enabled = rendering;
  Loop loop(p, FindUserProfile("default").value(), 0.6);
  loop.obstacle = kWallAngle;  // the door stop on the same phi_obs
  loop.proximity = Flat;
  PushResult r;
  for (int i = 0; i < 4000; ++i) {
    loop.Step(hand);
    r.min_gap = std::min(r.min_gap, Gap(loop.angle()));
  }
  r.held = loop.angle();
  r.lowest = r.held;
  for (int i = 0; i < 2000; ++i) {
    loop.Step(0.0);
    r.lowest = std::min(r.lowest, loop.angle());
  }
  return r;
}

TEST(ClosedLoopCollisionRendering, HoldsAPushBeforeTheObstacleThatTheDoorStopAloneLetsThrough) {
  const double hand = 30.0;  // [N m] 27 N at the outer handle, for 4 s
  const PushResult with = PushThenRelease(true, hand);
  const PushResult without = PushThenRelease(false, hand);
  std::printf(
      "with: min gap %.4f m, held at %.4f rad, after letting go down to %.4f rad; "
      "without: min gap %.4f m\n",
      with.min_gap, with.held, with.lowest, without.min_gap);
  EXPECT_GT(with.min_gap, 0.0);
  EXPECT_LT(without.min_gap, 0.0) << "the stop releases a door held at it: the push goes on";
  // Let go, the door is not pushed off: the observer is a cycle late, so for one cycle the
  // rendering still holds `hand`, which gives the door at most hand dt / J and the profile's
  // damping d (5 N m s/rad) stops that within J v / d = hand dt / d (6 mrad). A spring that
  // handed back what it stores pushes the door back about 10 mrad here.
  const double d = FindUserProfile("default")->damping;
  EXPECT_GE(with.lowest, with.held - hand * kDt / d);
}

}  // namespace
}  // namespace activedoor::impedance_control::testing
