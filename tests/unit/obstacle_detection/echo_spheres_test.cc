// EchoSpheres: one sphere per channel with an echo, on the sensor's axis at the door angle;
// the array's own verdict and a missing door angle decide whether there are any.
#include "activedoor/obstacle_detection/echo_spheres.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace activedoor::obstacle_detection {
namespace {

const std::vector<Echo> kEchoes{{true, 0.5}, {false, 0.0}, {true, 1.2}, {true, 0.3}};

TEST(EchoSpheres, EveryEchoIsASphereOnItsChannelsAxisAtTheDoorAngle) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  const auto spheres = EchoSpheres(g, kEchoes, ArrayStatus::kOk, 0.4);
  ASSERT_EQ(spheres.size(), 3u) << "channel 2 has no echo";
  const std::uint32_t channels[] = {1, 3, 4};
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const EchoSphere& s = spheres[k];
    EXPECT_EQ(s.channel, channels[k]);
    const std::size_t i = s.channel - 1;
    const Vec3 expected = g.EchoPoint(i, kEchoes[i].distance, 0.4);
    for (std::size_t a = 0; a < 3; ++a) EXPECT_EQ(s.center[a], expected[a]);
    EXPECT_EQ(s.radius, g.Radius(kEchoes[i].distance));
    EXPECT_EQ(s.confidence, 1.0F);
  }
}

TEST(EchoSpheres, DegradedArrayGivesHalfConfidence) {
  const auto spheres =
      EchoSpheres(UltrasonicArrayGeometry::Defaults(), kEchoes, ArrayStatus::kDegraded, 0.4);
  ASSERT_EQ(spheres.size(), 3u);
  for (const auto& s : spheres) EXPECT_EQ(s.confidence, 0.5F);
}

TEST(EchoSpheres, BlindOrFaultyArrayOrUnknownDoorAngleGivesNoSpheres) {
  const auto g = UltrasonicArrayGeometry::Defaults();
  EXPECT_TRUE(EchoSpheres(g, kEchoes, ArrayStatus::kBlind, 0.4).empty());
  EXPECT_TRUE(EchoSpheres(g, kEchoes, ArrayStatus::kFault, 0.4).empty());
  EXPECT_TRUE(EchoSpheres(g, kEchoes, ArrayStatus::kOk, std::nullopt).empty());
}

TEST(EchoSpheres, EchoesBeyondTheArraysChannelsAreIgnored) {
  std::vector<Echo> many(kUltrasonicChannels + 2, Echo{true, 1.0});
  EXPECT_EQ(EchoSpheres(UltrasonicArrayGeometry::Defaults(), many, ArrayStatus::kOk, 0.0).size(),
            kUltrasonicChannels);
}

}  // namespace
}  // namespace activedoor::obstacle_detection
