#include "activedoor/motion_control/trajectory.h"

#include <algorithm>
#include <cmath>

namespace activedoor::motion_control {

namespace {
constexpr double kMinDuration = 1e-9;  // [s]
}  // namespace

Trajectory Trajectory::Hold(const MotionState& state, double start) {
  Trajectory t;
  t.start_ = start;
  t.end_time_ = start;
  t.start_state_ = state;
  t.end_state_ = state;
  t.max_position_ = state.position;
  return t;
}

bool Trajectory::Append(double duration, double acceleration) {
  if (!(duration >= kMinDuration)) return true;  // nothing to add (also rejects NaN)
  if (count_ == kMaxSegments) return false;
  TrajectorySegment s{.start = end_time_,
                      .duration = duration,
                      .position = end_state_.position,
                      .velocity = end_state_.velocity,
                      .acceleration = acceleration};
  segments_[count_++] = s;
  double v_end = s.velocity + acceleration * duration;
  if (std::abs(v_end) < 1e-12) v_end = 0.0;  // a ramp meant to end at rest ends at rest
  const double p_end = s.position + (s.velocity + 0.5 * acceleration * duration) * duration;
  // The segment's highest point: its end, or where its velocity crosses zero downwards.
  max_position_ = std::max(max_position_, p_end);
  if (s.velocity > 0.0 && v_end < 0.0) {
    const double tz = -s.velocity / acceleration;
    max_position_ = std::max(max_position_, s.position + 0.5 * s.velocity * tz);
  }
  end_time_ += duration;
  end_state_ = {p_end, v_end};
  return true;
}

ReferenceState Trajectory::Sample(double t) const {
  if (t < start_) return {start_state_.position, start_state_.velocity, 0.0};
  if (t >= end_time_) {
    return {end_state_.position + end_state_.velocity * (t - end_time_), end_state_.velocity, 0.0};
  }
  // At most five pieces: a linear scan beats a search.
  std::size_t i = 0;
  while (i + 1 < count_ && t >= segments_[i + 1].start) ++i;
  const TrajectorySegment& s = segments_[i];
  const double dt = t - s.start;
  return {s.position + (s.velocity + 0.5 * s.acceleration * dt) * dt,
          s.velocity + s.acceleration * dt, s.acceleration};
}

}  // namespace activedoor::motion_control
