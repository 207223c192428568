#include "activedoor/impedance_control/collision_rendering.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace activedoor::impedance_control {
namespace {

std::string Bad(const char* name, double value, const char* rule) {
  std::ostringstream s;
  s << "collision_" << name << " = " << value << " " << rule;
  return s.str();
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

std::string CheckCollisionRenderingParams(const CollisionRenderingParams& p) {
  if (!(p.wall_clearance > 0.0 && Finite(p.wall_clearance))) {
    return Bad("wall_clearance", p.wall_clearance, "must be > 0 [m]");
  }
  if (!(p.spring_clearance > p.wall_clearance && Finite(p.spring_clearance))) {
    return Bad("spring_clearance", p.spring_clearance, "must exceed collision_wall_clearance");
  }
  if (!(p.damping_clearance > p.spring_clearance && Finite(p.damping_clearance))) {
    return Bad("damping_clearance", p.damping_clearance, "must exceed collision_spring_clearance");
  }
  const struct {
    const char* name;
    double value;
  } nonnegative[] = {{"zone_damping", p.zone_damping},
                     {"spring_stiffness", p.spring_stiffness},
                     {"wall_damping", p.wall_damping},
                     {"unknown_damping", p.unknown_damping}};
  for (const auto& [name, value] : nonnegative) {
    if (!(value >= 0.0 && Finite(value))) return Bad(name, value, "must be finite and >= 0");
  }
  if (!(p.wall_stiffness > 0.0 && Finite(p.wall_stiffness))) {
    return Bad("wall_stiffness", p.wall_stiffness, "must be > 0 [N/m]: a wall that gives");
  }
  if (!(p.standstill_speed > 0.0 && Finite(p.standstill_speed))) {
    return Bad("standstill_speed", p.standstill_speed, "must be > 0 [rad/s]");
  }
  return {};
}

Eigen::Vector3d RevolutePointJacobian(const Eigen::Vector3d& pivot, const Eigen::Vector3d& axis,
                                      const Eigen::Vector3d& point, double sign) {
  return (sign * axis.normalized()).cross(point - pivot);
}

Eigen::VectorXd JointTorques(const Eigen::Matrix3Xd& jacobian, const Eigen::Vector3d& force) {
  return jacobian.transpose() * force;
}

CollisionRenderingTorques CollisionRendering::Torques(const ObstacleProximity& o,
                                                      const Eigen::VectorXd& qdot,
                                                      const Eigen::VectorXd& hand,
                                                      double torque_limit) const {
  const CollisionRenderingParams& p = params_;
  const Eigen::Index n = qdot.size();
  CollisionRenderingTorques t{.damping = Eigen::VectorXd::Zero(n),
                              .conservative = Eigen::VectorXd::Zero(n)};
  if (!p.enabled || (o.zone == AvoidanceZone::kNone && o.distance > p.damping_clearance)) {
    return t;
  }
  if (o.zone == AvoidanceZone::kUnknown) {
    t.damping = -p.unknown_damping * qdot;
  } else {
    const Eigen::VectorXd g = JointTorques(o.jacobian, o.normal);  // J^T n [m]
    const double g2 = g.squaredNorm();
    t.approach_speed = -g.dot(qdot);
    const double approach = std::max(0.0, t.approach_speed);
    const double d = o.distance;
    const int zone = static_cast<int>(o.zone);
    const auto in = [&](AvoidanceZone z, double clearance) {
      return d <= clearance || zone >= static_cast<int>(z);
    };
    double damping_force = 0.0;
    double spring_force = 0.0;
    if (in(AvoidanceZone::kDamping, p.damping_clearance))
      damping_force += p.zone_damping * approach;
    if (in(AvoidanceZone::kRepulsiveSpring, p.spring_clearance)) {
      spring_force += p.spring_stiffness * std::max(0.0, p.spring_clearance - d);
    }
    if (in(AvoidanceZone::kStiffWall, p.wall_clearance)) {
      spring_force += p.wall_stiffness * std::max(0.0, p.wall_clearance - d);
      damping_force += p.wall_damping * approach;
    }
    // The safety bound of the conservative share (header), on what the drive can give.
    if (g2 > 0.0) {
      const double full = std::min(spring_force, torque_limit / g.cwiseAbs().maxCoeff());
      double allowed = t.approach_speed > 0.0 ? full : 0.0;
      if (qdot.norm() < p.standstill_speed) {
        const double approach_rate = t.approach_speed / std::sqrt(g2);  // [rad/s]
        const double ramp = std::clamp(approach_rate / p.standstill_speed, 0.0, 1.0) * full;
        // In contact the obstacle holds the door itself, and the observer's estimate holds
        // its reaction besides the hand: no push to hold there.
        const double push = d > 0.0 ? std::max(0.0, -hand.dot(g) / g2) : 0.0;  // [N] along -n
        allowed = std::max(ramp, std::min(full, push));
      }
      if (spring_force > allowed) {
        spring_force = allowed;
        t.bounded = true;
      }
    }
    t.damping = damping_force * g;
    t.conservative = spring_force * g;
    t.force = damping_force + spring_force;
  }
  // Within the actuator's limit: scale both shares alike, so the bound above still holds.
  const double peak = t.Total().cwiseAbs().maxCoeff();
  if (peak > torque_limit && peak > 0.0) {
    const double s = torque_limit / peak;
    t.damping *= s;
    t.conservative *= s;
    t.force *= s;
  }
  return t;
}

double CollisionRendering::Torque(const ObstacleProximity& obstacle, double velocity,
                                  double hand_torque, double torque_limit) const {
  return Torques(obstacle, Eigen::VectorXd::Constant(1, velocity),
                 Eigen::VectorXd::Constant(1, hand_torque), torque_limit)
      .Total()(0);
}

}  // namespace activedoor::impedance_control
