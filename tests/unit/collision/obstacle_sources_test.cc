// ObstacleSources: each source keeps its newest set, stale sets drop out, an empty sample keeps
// the surroundings known without clearing anyone's obstacles.
#include "activedoor/collision/obstacle_sources.h"

#include <gtest/gtest.h>

namespace activedoor::collision {
namespace {

constexpr std::int64_t kMs = 1'000'000;

Obstacle From(ObstacleSource source, std::uint32_t id) {
  Obstacle o;
  o.id = id;
  o.shape = ObstacleShape::kSphere;
  o.size = {0.1, 0.0, 0.0};
  o.source = source;
  return o;
}

std::vector<std::uint32_t> Ids(const ObstacleSources& s) {
  std::vector<std::uint32_t> ids;
  for (const Obstacle& o : s.merged()) ids.push_back(o.id);
  return ids;
}

TEST(ObstacleSources, NothingReceivedIsUnknownNotFree) {
  ObstacleSources s(100 * kMs);
  EXPECT_FALSE(s.Expire(0));
  EXPECT_FALSE(s.known());
  EXPECT_TRUE(s.merged().empty());
}

TEST(ObstacleSources, ASampleReplacesOnlyTheSourcesItCarries) {
  ObstacleSources s(100 * kMs);
  s.Receive(0, {From(ObstacleSource::kUltrasonic, 1), From(ObstacleSource::kUltrasonic, 2)});
  s.Receive(5 * kMs, {From(ObstacleSource::kStereoCamera, 501)});
  EXPECT_TRUE(s.Expire(5 * kMs));
  EXPECT_EQ(Ids(s), (std::vector<std::uint32_t>{501, 1, 2}));
  s.Receive(20 * kMs, {From(ObstacleSource::kUltrasonic, 3)});
  EXPECT_TRUE(s.Expire(20 * kMs));
  EXPECT_EQ(Ids(s), (std::vector<std::uint32_t>{501, 3})) << "the array's newest set only";
  EXPECT_FALSE(s.Expire(21 * kMs)) << "nothing changed";
}

TEST(ObstacleSources, FreshGroundTruthSupersedesTheSensedSources) {
  ObstacleSources s(100 * kMs);
  s.Receive(0, {From(ObstacleSource::kUltrasonic, 1)});
  s.Receive(0, {From(ObstacleSource::kSimulation, 1001)});
  EXPECT_TRUE(s.Expire(0));
  EXPECT_EQ(Ids(s), (std::vector<std::uint32_t>{1001}));
  s.Receive(120 * kMs, {From(ObstacleSource::kUltrasonic, 2)});
  EXPECT_TRUE(s.Expire(120 * kMs));
  EXPECT_EQ(Ids(s), (std::vector<std::uint32_t>{2})) << "stale truth: back to sensing";
}

TEST(ObstacleSources, AnEmptySampleKeepsTheSurroundingsKnownAndClearsNothing) {
  ObstacleSources s(100 * kMs);
  s.Receive(0, {From(ObstacleSource::kUltrasonic, 1)});
  s.Receive(60 * kMs, {});
  EXPECT_TRUE(s.Expire(60 * kMs));
  EXPECT_TRUE(s.known());
  EXPECT_EQ(Ids(s), (std::vector<std::uint32_t>{1})) << "an echo lingers up to its limit";
  // 100 ms after the echo's set it drops out; the empty sample of 60 ms still keeps it known.
  s.Receive(100 * kMs, {});
  EXPECT_FALSE(s.Expire(100 * kMs)) << "exactly at the limit a set is still fresh";
  EXPECT_TRUE(s.Expire(101 * kMs));
  EXPECT_TRUE(s.merged().empty());
  EXPECT_TRUE(s.known());
}

TEST(ObstacleSources, NoSampleWithinTheLimitMakesTheSurroundingsUnknown) {
  ObstacleSources s(100 * kMs);
  s.Receive(0, {});
  s.Expire(100 * kMs);
  EXPECT_TRUE(s.known());
  s.Expire(101 * kMs);
  EXPECT_FALSE(s.known());
  s.Receive(150 * kMs, {});
  s.Expire(150 * kMs);
  EXPECT_TRUE(s.known()) << "a fresh sample brings it back";
}

}  // namespace
}  // namespace activedoor::collision
