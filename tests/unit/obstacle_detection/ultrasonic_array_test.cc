// Where the ultrasonic array's echoes lie (UltrasonicArrayGeometry, shared with the simulator):
// the mounts turn with the door about the hinge axis, the echo lies along the turned axis, the
// sphere radius is the cone's half-width within its bounds; bad inputs name what is wrong.
#include "activedoor/obstacle_detection/ultrasonic_array.h"

#include <gtest/gtest.h>

#include <cmath>

namespace activedoor::obstacle_detection {
namespace {

TEST(UltrasonicArrayGeometry, ClosedDoorPutsTheMountsAtHingePlusDoorFramePosition) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  for (std::size_t i = 0; i < kUltrasonicChannels; ++i) {
    const Vec3 m = g.MountInCar(i, 0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(m[k], kDefaultHingeLower[k] + kDefaultUltrasonicMounts[i].position[k], 1e-12);
    }
  }
  // Channel 1 near the hinge, 4 at the tip.
  EXPECT_LT(g.mounts()[0].position[0], g.mounts()[3].position[0]);
}

TEST(UltrasonicArrayGeometry, OpeningSwingsTheTipOutboardAndKeepsItsDistanceToTheHinge) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  const Vec3 closed = g.MountInCar(3, 0.0);
  const Vec3 open = g.MountInCar(3, 1.0);
  EXPECT_LT(open[1], closed[1] - 0.5) << "left door: outboard is -y";
  EXPECT_LT(open[0], closed[0]);
  const auto dist = [](const Vec3& a, const Vec3& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  EXPECT_NEAR(dist(open, kDefaultHingeLower), dist(closed, kDefaultHingeLower), 1e-9);
  // The echo lies `distance` along the axis, which turned with the door.
  const Vec3 echo = g.EchoPoint(3, 0.5, 1.0);
  EXPECT_NEAR(dist(echo, open), 0.5, 1e-12);
  const Vec3 axis = g.AxisInCar(3, 1.0);
  EXPECT_LT(axis[0], -0.5) << "open by 1 rad the outboard normal points forward";
}

TEST(UltrasonicArrayGeometry, RadiusIsTheConesHalfWidthWithinItsBounds) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  const UltrasonicCone cone;
  EXPECT_NEAR(g.Radius(0.5), 0.5 * std::tan(cone.half_angle), 1e-12);
  EXPECT_EQ(g.Radius(0.01), cone.min_radius);
  EXPECT_EQ(g.Radius(4.0), cone.max_radius);
}

TEST(UltrasonicArrayGeometry, BadInputsAreErrorsNamingWhat) {
  std::array<UltrasonicMount, kUltrasonicChannels> mounts = kDefaultUltrasonicMounts;
  mounts[2].axis = {0, 0, 0};
  auto g = UltrasonicArrayGeometry::Create(mounts, kDefaultHingeLower, kDefaultHingeUpper, {});
  ASSERT_FALSE(g);
  EXPECT_NE(g.message().find("channel 3"), std::string::npos) << g.message();
  auto h = UltrasonicArrayGeometry::Create(kDefaultUltrasonicMounts, kDefaultHingeLower,
                                           kDefaultHingeLower, {});
  ASSERT_FALSE(h);
  EXPECT_NE(h.message().find("hinge"), std::string::npos) << h.message();
}

TEST(ParseNumbers, ReadsTheDefaultsBackAndNamesABadToken) {
  auto mounts = ParseNumbers(DefaultUltrasonicMountsText(), 12, "ultrasonic_mounts");
  ASSERT_TRUE(mounts) << mounts.message();
  EXPECT_EQ((*mounts)[9], kDefaultUltrasonicMounts[3].position[0]);
  EXPECT_EQ((*mounts)[11], kDefaultUltrasonicMounts[3].position[2]);
  auto bad = ParseNumbers("1 2 x", 3, "ultrasonic_axes");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("ultrasonic_axes: 'x'"), std::string::npos) << bad.message();
  auto few = ParseNumbers("1, 2", 3, "hinge_axis");
  ASSERT_FALSE(few);
  EXPECT_NE(few.message().find("expected 3"), std::string::npos) << few.message();
}

}  // namespace
}  // namespace activedoor::obstacle_detection
