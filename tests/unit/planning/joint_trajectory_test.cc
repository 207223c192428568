// The trajectory keeps the joint rate limits, passes every waypoint at rest, and a single-joint
// segment takes the time of the textbook trapezoid.
#include "activedoor/planning/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace activedoor::planning {
namespace {

JointRateLimits Limits() {
  JointRateLimits l;
  l.max_velocity = {1.0, 0.5};
  l.max_acceleration = {2.0, 4.0};
  return l;
}

TEST(JointTrajectory, SampledStatesKeepTheVelocityAndAccelerationLimits) {
  const std::vector<Eigen::Vector2d> waypoints = {{0.0, 0.0},    {0.3, -0.05}, {0.9, -0.6},
                                                  {1.45, -1.45}, {1.4, -1.45}, {1.4, -1.0}};
  auto t = JointTrajectory::Through(waypoints, Limits());
  ASSERT_TRUE(t.ok()) << t.message();
  const JointRateLimits l = Limits();
  Eigen::Vector2d peak_v = Eigen::Vector2d::Zero();
  Eigen::Vector2d peak_a = Eigen::Vector2d::Zero();
  const double dt = 1e-4;
  JointSample prev = t->At(0.0);
  for (double time = dt; time <= t->duration() + dt; time += dt) {
    const JointSample s = t->At(time);
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.qd(j)), l.max_velocity(j) * (1 + 1e-12)) << "t " << time;
      ASSERT_LE(std::abs(s.qdd(j)), l.max_acceleration(j) * (1 + 1e-12)) << "t " << time;
      // The reported velocity is the derivative of the position (within the step's curvature).
      ASSERT_NEAR((s.q(j) - prev.q(j)) / dt, 0.5 * (s.qd(j) + prev.qd(j)),
                  l.max_acceleration(j) * dt + 1e-9);
    }
    peak_v = peak_v.cwiseMax(s.qd.cwiseAbs());
    peak_a = peak_a.cwiseMax(s.qdd.cwiseAbs());
    prev = s;
  }
  // Some segment drives each joint to its acceleration limit.
  EXPECT_NEAR(peak_a(0), l.max_acceleration(0), 1e-9);
  EXPECT_NEAR(peak_a(1), l.max_acceleration(1), 1e-9);
  EXPECT_NEAR(peak_v(1), l.max_velocity(1), 1e-9);  // joint 2's long segment cruises
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const JointSample s = t->At(t->knots()[k]);
    EXPECT_NEAR((s.q - waypoints[k]).norm(), 0.0, 1e-12) << "waypoint " << k;
    EXPECT_NEAR(s.qd.norm(), 0.0, 1e-9) << "waypoint " << k;
  }
}

TEST(JointTrajectory, SingleJointSegmentsTakeTheTrapezoidAndTriangleTimes) {
  // Joint 1 over 1.45 rad at 1 rad/s, 2 rad/s^2: 0.5 s up, 0.95 s cruise, 0.5 s down.
  auto trapezoid = JointTrajectory::Through({{0.0, 0.0}, {1.45, 0.0}}, Limits());
  ASSERT_TRUE(trapezoid.ok());
  EXPECT_NEAR(trapezoid->duration(), 1.95, 1e-12);
  // Joint 1 over 0.2 rad: a triangle of 2 sqrt(0.2 / 2) s.
  auto triangle = JointTrajectory::Through({{0.0, 0.0}, {0.2, 0.0}}, Limits());
  ASSERT_TRUE(triangle.ok());
  EXPECT_NEAR(triangle->duration(), 2.0 * std::sqrt(0.1), 1e-12);
}

TEST(JointTrajectory, RejectsLimitsOfZeroNamingTheJoint) {
  JointRateLimits l = Limits();
  l.max_acceleration(1) = 0.0;
  auto t = JointTrajectory::Through({{0.0, 0.0}, {1.0, 0.0}}, l);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.message().find("joint 2"), std::string::npos) << t.message();
}

}  // namespace
}  // namespace activedoor::planning
