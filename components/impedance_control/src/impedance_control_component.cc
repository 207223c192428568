#include "activedoor/impedance_control/impedance_control_component.h"

#include <cmath>
#include <limits>

namespace activedoor::impedance_control {
namespace {

constexpr double kNominalPeriod = 1e-3;  // [s] first cycle after a (re)start

bool Has(const msg::SensorFrame& frame, msg::SensorSignal signal) {
  return (frame.valid_mask() & (1u << static_cast<unsigned>(signal))) != 0;
}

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
  return {};
}

bool ImpedanceControlComponent::Active() const {
  const msg::DoorMode* mode = mode_.latest();
  return mode != nullptr && mode->active_law() == msg::LAW_IMPEDANCE_CONTROL;
}

double ImpedanceControlComponent::ObstaclePosition() const {
  const msg::CollisionState* c = collision_.latest();
  if (c == nullptr || c->max_collision_free_position().empty()) {
    return std::numeric_limits<double>::infinity();
  }
  const double phi_obs = c->max_collision_free_position()[0];
  return std::isfinite(phi_obs) ? phi_obs : std::numeric_limits<double>::infinity();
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

  ControllerInput in;
  in.state.position = estimate.position()[0];
  in.state.velocity = estimate.velocity()[0];
  in.state.acceleration = estimate.acceleration().empty() ? 0.0 : estimate.acceleration()[0];
  in.state.inclination = {.pitch = estimate.inclination()[0], .roll = estimate.inclination()[1]};
  in.obstacle_position = ObstaclePosition();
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
