// A reference trajectory of the door angle: a chain of at most kMaxSegments pieces of constant
// acceleration (thesis 5.2.3.2: quadratic polynomials in time). Position and velocity are
// continuous across pieces by construction; the acceleration steps between them (a trapezoid or
// triangle in velocity). Times are absolute [s] on the caller's clock, so a replan can sample
// the running trajectory "now" and start the next one from exactly that state.
#pragma once

#include <array>
#include <cstddef>

namespace activedoor::motion_control {

// (phi_r, phidot_r, phiddot_r) [rad, rad/s, rad/s^2].
struct ReferenceState {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

// Position and velocity of the door or of a reference [rad, rad/s].
struct MotionState {
  double position = 0.0;
  double velocity = 0.0;
};

// phi(t) = position + velocity (t - start) + acceleration (t - start)^2 / 2 on
// [start, start + duration).
struct TrajectorySegment {
  double start = 0.0;         // [s]
  double duration = 0.0;      // [s] > 0
  double position = 0.0;      // [rad] at start
  double velocity = 0.0;      // [rad/s] at start
  double acceleration = 0.0;  // [rad/s^2]
};

class Trajectory {
 public:
  static constexpr std::size_t kMaxSegments = 5;

  // A trajectory that rests at `state` from `start` on (velocity kept if non-zero).
  static Trajectory Hold(const MotionState& state, double start);

  // Appends a piece that starts where the last one ends (or at `state` for the first);
  // pieces shorter than 1 ns are dropped. Returns false when full.
  bool Append(double duration, double acceleration);

  // The reference at time t [s]. Before start: the start state. After the end: the end
  // position moving on with the end velocity (zero for every plan ending at rest), zero
  // acceleration.
  ReferenceState Sample(double t) const;

  double start_time() const { return start_; }
  double end_time() const { return end_time_; }
  double duration() const { return end_time_ - start_; }
  const MotionState& start_state() const { return start_state_; }
  const MotionState& end_state() const { return end_state_; }
  // The largest position the reference reaches at any time up to its end.
  double max_position() const { return max_position_; }
  std::size_t segment_count() const { return count_; }
  const TrajectorySegment& segment(std::size_t i) const { return segments_[i]; }

 private:
  std::array<TrajectorySegment, kMaxSegments> segments_{};
  std::size_t count_ = 0;
  double start_ = 0.0;
  double end_time_ = 0.0;
  MotionState start_state_;
  MotionState end_state_;
  double max_position_ = 0.0;
};

}  // namespace activedoor::motion_control
