// The obstacle sets of several sources (ultrasonic array, stereo camera, the own vehicle body,
// a simulator's ground truth) merged into the one set a CollisionScene checks. Each source keeps
// only its newest set; a set older than the freshness limit is dropped, so an obstacle that was
// last seen long ago no longer limits the door, and a source that fell silent no longer counts
// as watching. A sample is attributed to the sources of the obstacles it carries; a sample with
// no obstacles says only that its publisher is alive and sees nothing (ObstacleSet has no
// set-level source), so it clears nothing: what a source reported lingers until its freshness
// limit, which errs on the side of a blocked door.
//
// A simulator's ground truth (ObstacleSource::kSimulation) is exact: while it is fresh it
// supersedes the sensed sources, so a run on ground truth compares the door on the true scene
// with the same door on its sensors (activedoor sim --ground-truth-obstacles).
//
// Time is the context's (simulated or steady) clock, passed in.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "activedoor/collision/obstacle.h"

namespace activedoor::collision {

inline constexpr std::size_t kObstacleSourceCount = 4;

class ObstacleSources {
 public:
  // `freshness_limit_ns` > 0: how long a source's set and the topic itself stay valid.
  explicit ObstacleSources(std::int64_t freshness_limit_ns);

  // One obstacle_set sample received at `now_ns`: replaces the set of every source it carries.
  void Receive(std::int64_t now_ns, const std::vector<Obstacle>& obstacles);
  // Drops what is older than the freshness limit at `now_ns`. Returns true when the merged set
  // changed (by a Receive since the last call or by dropping a source).
  bool Expire(std::int64_t now_ns);

  // Whether any sample (even an empty one) arrived within the freshness limit of the last
  // Expire(): false means the door's surroundings are unknown.
  bool known() const { return known_; }
  // The fresh sources' obstacles, in source order; only the ground truth's while it is fresh.
  const std::vector<Obstacle>& merged() const { return merged_; }
  void Clear();

 private:
  struct SourceSet {
    std::optional<std::int64_t> received_ns;
    std::vector<Obstacle> obstacles;
  };
  void Merge();

  std::int64_t freshness_limit_ns_;
  std::array<SourceSet, kObstacleSourceCount> sources_;
  std::optional<std::int64_t> last_sample_ns_;
  std::vector<Obstacle> merged_;
  bool changed_ = false;
  bool known_ = false;
};

}  // namespace activedoor::collision
