#include "activedoor/impedance_control/impedance_control_component.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace activedoor::impedance_control {
namespace {

constexpr double kNominalPeriod = 1e-3;  // [s] first cycle after a (re)start

bool Has(const msg::SensorFrame& frame, msg::SensorSignal signal) {
  return (frame.valid_mask() & (1u << static_cast<unsigned>(signal))) != 0;
}

Eigen::Vector3d ToEigen(const msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

runtime::Status ImpedanceControlComponent::OnConfigure() {
  ImpedanceControllerParams p;
  const std::optional<Scheme> scheme = ParseScheme(scheme_.value());
  if (!scheme) {
    return runtime::Error{name() + ": parameter scheme = '" + scheme_.value() +
                          "' is not one of open_loop_force, force_feedback_pd, "
                          "position_based_force_feedback, position_based_force_observer"};
  }
  p.scheme = *scheme;
  p.torque_limit = torque_limit_;
  p.feed_forward.inertia_compensation = inertia_compensation_;
  p.impedance.damping.stiction_torque = stiction_torque_;
  p.impedance.damping.threshold_speed = damping_threshold_speed_;
  p.impedance.damping.slope_speed = damping_slope_speed_;
  p.impedance.notch.stiffness = notch_stiffness_;
  p.impedance.notch.damping = notch_damping_;
  p.impedance.notch.breakaway_torque = notch_breakaway_torque_;
  p.impedance.notch.fade_distance = notch_fade_distance_;
  p.impedance.stop.margin = stop_margin_;
  p.impedance.stop.wall_stiffness = stop_wall_stiffness_;
  p.impedance.stop.retract_speed = stop_retract_speed_;
  p.impedance.stop.wall_damping = stop_wall_damping_;
  p.impedance.stop.return_speed = stop_return_speed_;
  p.impedance.stop.brake_dead_time = stop_brake_dead_time_;
  p.impedance.lock.speed_min = lock_speed_min_;
  p.impedance.lock.speed_max = lock_speed_max_;
  p.impedance.lock.seal_energy = lock_seal_energy_;
  p.impedance.lock.zone = lock_zone_;
  p.impedance.lock.gain = lock_gain_;
  p.force_feedback.kp = force_kp_;
  p.force_feedback.kd = force_kd_;
  p.collision.enabled = collision_rendering_;
  p.collision.damping_clearance = collision_damping_clearance_;
  p.collision.spring_clearance = collision_spring_clearance_;
  p.collision.wall_clearance = collision_wall_clearance_;
  p.collision.zone_damping = collision_zone_damping_;
  p.collision.spring_stiffness = collision_spring_stiffness_;
  p.collision.wall_stiffness = collision_wall_stiffness_;
  p.collision.wall_damping = collision_wall_damping_;
  p.collision.unknown_damping = collision_unknown_damping_;
  if (std::string why = CheckImpedanceControllerParams(p); !why.empty()) {
    return runtime::Error{name() + ": parameter " + why};
  }
  const std::optional<UserProfile> profile = FindUserProfile(profile_.value());
  if (!profile) {
    return runtime::Error{name() + ": parameter profile = '" + profile_.value() +
                          "' names no user profile (default, light, heavy, undamped, damped, "
                          "gentle_stop, no_notch)"};
  }
  start_profile_ = *profile;
  controller_.emplace(door_model::SwingDoorModel(), p, start_profile_);
  return {};
}

runtime::Status ImpedanceControlComponent::OnActivate() {
  controller_->Reset();
  controller_->SetProfile(start_profile_);
  running_ = false;
  angles_.fill({0, 0.0});
  next_angle_ = 0;
  last_normal_.setZero();
  return {};
}

bool ImpedanceControlComponent::Active() const {
  const msg::DoorMode* mode = mode_.latest();
  return mode != nullptr && mode->active_law() == msg::LAW_IMPEDANCE_CONTROL;
}

const msg::CollisionState* ImpedanceControlComponent::FreshCollision(std::uint64_t stamp) const {
  const msg::CollisionState* c = collision_.latest();
  if (c == nullptr || !c->obstacles_known() || c->zone() == msg::ZONE_UNKNOWN ||
      c->max_collision_free_position().empty() || std::isnan(c->max_collision_free_position()[0])) {
    return nullptr;
  }
  // Age in the door's own time: how old the door state behind phi_obs is.
  const std::uint64_t checked = c->door_estimate_stamp_ns();
  if (stamp > checked && static_cast<double>(stamp - checked) * 1e-9 > collision_timeout_) {
    return nullptr;
  }
  return c;
}

double ImpedanceControlComponent::ObstaclePosition(const msg::CollisionState* c, double phi) const {
  if (c == nullptr) return phi;  // unknown: no further opening from where the door stands
  const double phi_obs = c->max_collision_free_position()[0];
  return std::isfinite(phi_obs) ? phi_obs : std::numeric_limits<double>::infinity();
}

double ImpedanceControlComponent::AngleAt(std::uint64_t stamp, double fallback) const {
  for (const auto& [s, angle] : angles_) {
    if (s == stamp && s != 0) return angle;
  }
  return fallback;
}

ObstacleProximity ImpedanceControlComponent::Proximity(const msg::CollisionState* c, double phi) {
  ObstacleProximity o;
  const auto zone = c == nullptr ? msg::ZONE_UNKNOWN : c->zone();
  if (zone >= msg::ZONE_UNKNOWN) {  // also a value beyond the enum
    o.zone = AvoidanceZone::kUnknown;
    return o;
  }
  o.zone = static_cast<AvoidanceZone>(zone);
  const double distance = c->minimum_distance();
  if (zone == msg::ZONE_NONE && !(distance <= collision_damping_clearance_)) return o;
  const Eigen::Vector3d door = ToEigen(c->nearest_point_door());
  const Eigen::Vector3d obstacle = ToEigen(c->nearest_point_obstacle());
  if (!std::isfinite(distance) || !Finite(door) || !Finite(obstacle)) {
    o.zone = AvoidanceZone::kUnknown;  // an invalid state is no free space either
    return o;
  }
  // The normal from the obstacle to the door; in contact the points coincide or swap, so the
  // last one from outside stands.
  const Eigen::Vector3d gap = door - obstacle;
  if (distance > 0.0 && gap.norm() > 1e-6) last_normal_ = gap.normalized();
  if (last_normal_.isZero()) {
    o.zone = AvoidanceZone::kUnknown;
    return o;
  }
  o.normal = last_normal_;
  // Carry the door's nearest point from the angle the check placed it at to the angle now
  // (the check runs every 10 ms, the law every 1 ms): the door turns by -phi about the axis.
  const door_model::SwingDoorModelParams& m = controller_->model().params();
  const Eigen::Vector3d axis = (m.hinge_upper - m.hinge_lower).normalized();
  const double turned = phi - AngleAt(c->door_estimate_stamp_ns(), phi);
  const Eigen::Vector3d now =
      m.hinge_lower + Eigen::AngleAxisd(-turned, axis) * (door - m.hinge_lower);
  o.distance = distance + o.normal.dot(now - door);
  o.jacobian = RevolutePointJacobian(m.hinge_lower, axis, now);
  return o;
}

std::optional<double> ImpedanceControlComponent::MeasuredActuatorTorque(double phi) const {
  const msg::SensorFrame* f = frames_.latest();
  if (f == nullptr || !Has(*f, msg::SENSOR_ACTUATOR_FORCE) || f->actuator_force().empty()) {
    return std::nullopt;
  }
  if (runtime::ToSeconds(Now() - frames_.received_at()) > force_sensor_timeout_) {
    return std::nullopt;
  }
  // Virtual work: tau_a = F_a dx/dphi.
  return f->actuator_force()[0] * controller_->actuator_model().StrokeRate(phi);
}

void ImpedanceControlComponent::PublishBrake(const msg::DoorEstimate& estimate) {
  // Without a valid estimate the law cannot act; the holding brake keeps a door on a slope
  // where it is (DISABLED would release it).
  out_.mode(msg::ACTUATOR_MODE_BRAKE);
  out_.source(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL);
  out_.torque({0.0});
  out_.torque_limit({torque_limit_.value()});
  out_.input_stamp_ns(estimate.header().stamp_ns());
  if (auto s = command_.Publish(out_); !s) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1), s.message());
  }
}

void ImpedanceControlComponent::OnEstimate(const msg::DoorEstimate& estimate) {
  if (!Active()) {
    if (running_) controller_->Reset();
    running_ = false;
    return;
  }
  if (!estimate.valid() || estimate.position().empty() || estimate.velocity().empty()) {
    controller_->Reset();
    running_ = false;
    PublishBrake(estimate);
    return;
  }
  const std::uint64_t stamp = estimate.header().stamp_ns();
  double dt = kNominalPeriod;
  if (running_ && stamp > previous_stamp_ns_ &&
      static_cast<double>(stamp - previous_stamp_ns_) * 1e-9 <= max_gap_) {
    dt = static_cast<double>(stamp - previous_stamp_ns_) * 1e-9;
  } else if (running_ || stamp <= previous_stamp_ns_) {
    controller_->Reset();  // a gap or a reordered estimate: start over from the door as it is
  }
  previous_stamp_ns_ = stamp;
  running_ = true;
  angles_[next_angle_] = {stamp, estimate.position()[0]};
  next_angle_ = (next_angle_ + 1) % angles_.size();

  ControllerInput in;
  in.state.position = estimate.position()[0];
  in.state.velocity = estimate.velocity()[0];
  in.state.acceleration = estimate.acceleration().empty() ? 0.0 : estimate.acceleration()[0];
  in.state.inclination = {.pitch = estimate.inclination()[0], .roll = estimate.inclination()[1]};
  const msg::CollisionState* collision = FreshCollision(stamp);
  in.obstacle_position = ObstaclePosition(collision, in.state.position);
  in.obstacle = Proximity(collision, in.state.position);
  in.external_torque = estimate.external_torque().empty() ? 0.0 : estimate.external_torque()[0];
  in.measured_actuator_torque = MeasuredActuatorTorque(in.state.position);
  in.dt = dt;
  last_ = controller_->Step(in);

  out_.mode(msg::ACTUATOR_MODE_TORQUE);
  out_.source(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL);
  out_.torque({last_.torque});
  out_.torque_limit({torque_limit_.value()});
  out_.input_stamp_ns(stamp);
  if (auto s = command_.Publish(out_); !s) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1), s.message());
  }
}

void ImpedanceControlComponent::OnUserCommand(const msg::UserCommand& command) {
  const msg::UserProfile& m = command.profile();
  const std::string requested = m.name().c_str();
  UserProfile p;
  if (m.relative_mass() > 0.0) {
    p = {.name = requested.empty() ? std::string("custom") : requested,
         .relative_mass = m.relative_mass(),
         .damping = m.damping(),
         .door_notch = m.door_notch(),
         .max_deceleration = m.max_deceleration(),
         .stop_damping = m.stop_damping(),
         .release_time = m.release_time(),
         .max_opening =
             m.max_opening() > 0.0 ? m.max_opening() : controller_->profile().max_opening};
  } else if (!requested.empty()) {
    const std::optional<UserProfile> named = FindUserProfile(requested);
    if (!named) {
      logger().Warn("user_command: profile '" + requested + "' is unknown; keeping '" +
                    controller_->profile().name + "'");
      return;
    }
    p = *named;
    if (m.max_opening() > 0.0) p.max_opening = m.max_opening();
  } else {
    return;  // no profile in this command: keep the current one
  }
  if (std::string why = CheckUserProfile(p); !why.empty()) {
    logger().Warn("user_command: " + why + "; keeping '" + controller_->profile().name + "'");
    return;
  }
  controller_->SetProfile(p);
}

}  // namespace activedoor::impedance_control
