#include "activedoor/collision/obstacle_sources.h"

namespace activedoor::collision {

ObstacleSources::ObstacleSources(std::int64_t freshness_limit_ns)
    : freshness_limit_ns_(freshness_limit_ns) {}

void ObstacleSources::Receive(std::int64_t now_ns, const std::vector<Obstacle>& obstacles) {
  last_sample_ns_ = now_ns;
  std::array<bool, kObstacleSourceCount> carried{};
  for (const Obstacle& o : obstacles) {
    const auto s = static_cast<std::size_t>(o.source);
    if (s >= kObstacleSourceCount) continue;
    if (!carried[s]) sources_[s].obstacles.clear();
    carried[s] = true;
    sources_[s].obstacles.push_back(o);
    sources_[s].received_ns = now_ns;
  }
  for (bool c : carried) changed_ = changed_ || c;
}

bool ObstacleSources::Expire(std::int64_t now_ns) {
  for (SourceSet& s : sources_) {
    if (s.received_ns && now_ns - *s.received_ns > freshness_limit_ns_) {
      s.received_ns.reset();
      s.obstacles.clear();
      changed_ = true;
    }
  }
  known_ = last_sample_ns_ && now_ns - *last_sample_ns_ <= freshness_limit_ns_;
  if (!changed_) return false;
  Merge();
  changed_ = false;
  return true;
}

void ObstacleSources::Merge() {
  merged_.clear();
  const SourceSet& truth = sources_[static_cast<std::size_t>(ObstacleSource::kSimulation)];
  if (truth.received_ns) {
    merged_ = truth.obstacles;
    return;
  }
  for (const SourceSet& s : sources_) {
    merged_.insert(merged_.end(), s.obstacles.begin(), s.obstacles.end());
  }
}

void ObstacleSources::Clear() {
  sources_ = {};
  last_sample_ns_.reset();
  merged_.clear();
  changed_ = true;
  known_ = false;
}

}  // namespace activedoor::collision
