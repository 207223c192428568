// Danger levels at and around their boundaries, and the stopping margin of Eq. (3.9).
#include "activedoor/collision/danger_levels.h"

#include <gtest/gtest.h>

#include <cmath>

namespace activedoor::collision {
namespace {

TEST(StoppingAngle, DeadTimeTravelPlusBrakingAngle) {
  DangerParams p;
  p.dead_time = 0.013;
  p.max_deceleration = 10.0;
  // Eq. (3.9) at 1 rad/s: 0.013 s * 1 rad/s + 1^2 / (2 * 10) = 0.063 rad; the sign of the speed
  // does not matter.
  EXPECT_DOUBLE_EQ(StoppingAngle(p, 1.0), 0.063);
  EXPECT_DOUBLE_EQ(StoppingAngle(p, -1.0), 0.063);
  EXPECT_DOUBLE_EQ(StoppingAngle(p, 0.0), 0.0);
}

TEST(Classify, EachBoundaryBelongsToTheMoreDangerousLevel) {
  const DangerParams p;  // 0.15 / 0.08 / 0.03 m
  const double up = 1e-9;
  EXPECT_EQ(Classify(p, -0.01, 0.0), DangerLevel::kCollision);
  EXPECT_EQ(Classify(p, 0.0, 0.0), DangerLevel::kCollision);
  EXPECT_EQ(Classify(p, p.wall_clearance, 0.0), DangerLevel::kStiffWall);
  EXPECT_EQ(Classify(p, p.wall_clearance + up, 0.0), DangerLevel::kRepulsiveSpring);
  EXPECT_EQ(Classify(p, p.spring_clearance, 0.0), DangerLevel::kRepulsiveSpring);
  EXPECT_EQ(Classify(p, p.spring_clearance + up, 0.0), DangerLevel::kDamping);
  EXPECT_EQ(Classify(p, p.damping_clearance, 0.0), DangerLevel::kDamping);
  EXPECT_EQ(Classify(p, p.damping_clearance + up, 0.0), DangerLevel::kNone);
}

TEST(Classify, TheStoppingMarginWidensEveryZone) {
  const DangerParams p;
  const double m = 0.05;
  EXPECT_EQ(Classify(p, p.wall_clearance + m, m), DangerLevel::kStiffWall);
  EXPECT_EQ(Classify(p, p.spring_clearance + m, m), DangerLevel::kRepulsiveSpring);
  EXPECT_EQ(Classify(p, p.damping_clearance + m, m), DangerLevel::kDamping);
  EXPECT_EQ(Classify(p, p.damping_clearance + m + 1e-9, m), DangerLevel::kNone);
}

TEST(DangerParams, ValidateNamesTheBadKey) {
  DangerParams p;
  p.spring_clearance = 0.2;  // above the damping clearance
  const auto status = p.Validate();
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("damping_clearance"), std::string::npos) << status.message();
  p = DangerParams{};
  p.max_deceleration = 0.0;
  EXPECT_NE(p.Validate().message().find("max_deceleration"), std::string::npos);
  EXPECT_TRUE(DangerParams{}.Validate().ok());
}

}  // namespace
}  // namespace activedoor::collision
