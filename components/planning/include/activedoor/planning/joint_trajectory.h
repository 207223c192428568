// A time-parameterised joint trajectory through the path's waypoints for motion control.
// Each segment is a straight joint-space line travelled with a trapezoidal velocity profile
// (a triangle when the segment is short), synchronised over the joints: both joints share one
// path parameter s(t) in [0, 1], whose velocity and acceleration limits are the tightest of
// v_max,j / |dq_j| and a_max,j / |dq_j|, so the limiting joint moves time-optimally at its
// limits and the other one stays inside them. The door stops at every waypoint: the trajectory
// then runs exactly along the checked straight segments (a blend would cut corners the
// validity checker never saw), and a simplified path has few waypoints.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "activedoor/runtime/result.h"

namespace activedoor::planning {

struct JointRateLimits {
  Eigen::Vector2d max_velocity = Eigen::Vector2d::Zero();      // [rad/s] or [m/s], > 0
  Eigen::Vector2d max_acceleration = Eigen::Vector2d::Zero();  // [rad/s^2] or [m/s^2], > 0
};
runtime::Status Validate(const JointRateLimits& limits);

struct JointSample {
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  Eigen::Vector2d qd = Eigen::Vector2d::Zero();
  Eigen::Vector2d qdd = Eigen::Vector2d::Zero();
};

class JointTrajectory {
 public:
  // Fails on fewer than one waypoint, a non-finite waypoint, or invalid limits. Repeated
  // waypoints are dropped.
  static runtime::Expected<JointTrajectory> Through(const std::vector<Eigen::Vector2d>& waypoints,
                                                    const JointRateLimits& limits);

  double duration() const { return knots_.empty() ? 0.0 : knots_.back(); }  // [s]
  // Waypoint times [s], starting at 0; one more than segments.
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return points_; }
  // The state at time t [s] from the start; held at the ends outside [0, duration()].
  JointSample At(double t) const;

 private:
  struct Segment {
    double accel_time = 0.0;  // [s] also the deceleration time
    double total_time = 0.0;  // [s]
    double s_acc = 0.0;       // [1/s^2] path parameter acceleration
    double s_vel = 0.0;       // [1/s] path parameter cruise (peak) velocity
  };
  std::vector<Eigen::Vector2d> points_;
  std::vector<Segment> segments_;
  std::vector<double> knots_;
};

}  // namespace activedoor::planning
