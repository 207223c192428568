#include "activedoor/planning/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace activedoor::planning {

runtime::Status Validate(const JointRateLimits& limits) {
  for (int j = 0; j < 2; ++j) {
    if (!(limits.max_velocity(j) > 0.0) || !std::isfinite(limits.max_velocity(j)) ||
        !(limits.max_acceleration(j) > 0.0) || !std::isfinite(limits.max_acceleration(j))) {
      return runtime::Error{"planning: joint " + std::to_string(j + 1) +
                            " needs a finite max_velocity and max_acceleration > 0"};
    }
  }
  return runtime::Status::Ok();
}

runtime::Expected<JointTrajectory> JointTrajectory::Through(
    const std::vector<Eigen::Vector2d>& waypoints, const JointRateLimits& limits) {
  if (runtime::Status s = Validate(limits); !s.ok()) return runtime::Error{s.message()};
  if (waypoints.empty()) return runtime::Error{"planning: a trajectory needs a waypoint"};
  JointTrajectory t;
  for (const Eigen::Vector2d& p : waypoints) {
    if (!p.allFinite()) return runtime::Error{"planning: a waypoint is not finite"};
    if (t.points_.empty() || (p - t.points_.back()).cwiseAbs().maxCoeff() > 0.0) {
      t.points_.push_back(p);
    }
  }
  t.knots_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < t.points_.size(); ++k) {
    const Eigen::Vector2d dq = (t.points_[k + 1] - t.points_[k]).cwiseAbs();
    double v = std::numeric_limits<double>::infinity();
    double a = v;
    for (int j = 0; j < 2; ++j) {
      if (dq(j) > 0.0) {
        v = std::min(v, limits.max_velocity(j) / dq(j));
        a = std::min(a, limits.max_acceleration(j) / dq(j));
      }
    }
    Segment seg;
    seg.s_acc = a;
    if (v * v / a >= 1.0) {  // triangle: the peak velocity is not reached within s = 1
      seg.accel_time = std::sqrt(1.0 / a);
      seg.s_vel = a * seg.accel_time;
      seg.total_time = 2.0 * seg.accel_time;
    } else {
      seg.accel_time = v / a;
      seg.s_vel = v;
      seg.total_time = 2.0 * seg.accel_time + (1.0 - v * v / a) / v;
    }
    t.segments_.push_back(seg);
    t.knots_.push_back(t.knots_.back() + seg.total_time);
  }
  return t;
}

JointSample JointTrajectory::At(double time) const {
  JointSample out;
  if (segments_.empty() || time <= 0.0) {
    out.q = points_.front();
    return out;
  }
  if (time >= duration()) {
    out.q = points_.back();
    return out;
  }
  const auto k = static_cast<std::size_t>(std::upper_bound(knots_.begin(), knots_.end(), time) -
                                          knots_.begin() - 1);
  const Segment& seg = segments_[k];
  const double tau = time - knots_[k];
  const double ta = seg.accel_time;
  const double tt = seg.total_time;
  double s = 0.0;
  double sd = 0.0;
  double sdd = 0.0;
  if (tau < ta) {
    s = 0.5 * seg.s_acc * tau * tau;
    sd = seg.s_acc * tau;
    sdd = seg.s_acc;
  } else if (tau <= tt - ta) {
    s = 0.5 * seg.s_acc * ta * ta + seg.s_vel * (tau - ta);
    sd = seg.s_vel;
  } else {
    const double r = tt - tau;
    s = 1.0 - 0.5 * seg.s_acc * r * r;
    sd = seg.s_acc * r;
    sdd = -seg.s_acc;
  }
  const Eigen::Vector2d dq = points_[k + 1] - points_[k];
  out.q = points_[k] + s * dq;
  out.qd = sd * dq;
  out.qdd = sdd * dq;
  return out;
}

}  // namespace activedoor::planning
