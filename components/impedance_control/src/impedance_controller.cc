#include "activedoor/impedance_control/impedance_controller.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

namespace activedoor::impedance_control {
namespace {

constexpr std::array<std::pair<Scheme, const char*>, 4> kSchemeNames = {{
    {Scheme::kOpenLoopForce, "open_loop_force"},
    {Scheme::kForceFeedbackPd, "force_feedback_pd"},
    {Scheme::kPositionBasedForceFeedback, "position_based_force_feedback"},
    {Scheme::kPositionBasedForceObserver, "position_based_force_observer"},
}};

std::string Bad(const char* name, double value, const char* rule) {
  std::ostringstream s;
  s << name << " = " << value << " " << rule;
  return s.str();
}

}  // namespace

const char* ToString(Scheme scheme) {
  for (const auto& [s, name] : kSchemeNames) {
    if (s == scheme) return name;
  }
  return "unknown";
}

std::optional<Scheme> ParseScheme(const std::string& name) {
  for (const auto& [s, n] : kSchemeNames) {
    if (name == n) return s;
  }
  return std::nullopt;
}

std::string CheckImpedanceControllerParams(const ImpedanceControllerParams& p) {
  const double c = p.feed_forward.inertia_compensation;
  if (!(c >= 0.0 && c <= 0.9)) return Bad("inertia_compensation", c, "must lie in [0, 0.9]");
  const SyntheticDampingParams& d = p.impedance.damping;
  if (!(d.stiction_torque >= 0.0)) return Bad("stiction_torque", d.stiction_torque, "must be >= 0");
  if (!(d.slope_speed > 0.0 && d.threshold_speed > d.slope_speed)) {
    return Bad("threshold_speed", d.threshold_speed,
               "must exceed slope_speed, which must be > 0 (finite slope through zero)");
  }
  const DoorNotchParams& n = p.impedance.notch;
  if (!(n.stiffness > 0 && n.damping >= 0 && n.breakaway_torque > 0 && n.fade_distance > 0 &&
        n.engage_speed > 0 && n.engage_time >= 0)) {
    return Bad("notch_stiffness", n.stiffness,
               "and the other notch gains must be > 0 (engage_time, damping >= 0)");
  }
  const VariableDoorStopParams& s = p.impedance.stop;
  if (!(s.margin >= 0 && s.wall_stiffness > 0 && s.standstill_speed > 0 && s.hold_zone > 0 &&
        s.retract_speed > 0 && s.rearm_distance > 0 && s.wall_damping > 0 && s.return_range > 0 &&
        s.rebound_time > 0 && s.settle_time > 0 && s.brake_dead_time >= 0)) {
    return Bad("stop_wall_stiffness", s.wall_stiffness,
               "and the other stop parameters must be > 0 (margin, brake_dead_time >= 0)");
  }
  if (!(s.return_speed > 0 && s.return_speed <= s.retract_speed)) {
    return Bad("stop_return_speed", s.return_speed,
               "must lie in (0, stop_retract_speed]: a return must not pass for a user's reversal");
  }
  const LockingSupportParams& l = p.impedance.lock;
  if (!(l.speed_min > 0 && l.speed_max > l.speed_min)) {
    return Bad("lock_speed_max", l.speed_max,
               "must exceed lock_speed_min, which must be > 0 (the lock's speed window)");
  }
  if (!(l.seal_energy >= 0 && l.zone > 0 && l.ramp_distance > 0 && l.gain >= 0 &&
        l.engage_speed > 0)) {
    return Bad("lock_zone", l.zone, "and the other locking support parameters must be > 0");
  }
  const ForceFeedbackParams& f = p.force_feedback;
  if (!(f.kp >= 0 && f.kd >= 0 && f.derivative_filter > 0)) {
    return Bad("force_kp", f.kp, "and force_kd must be >= 0, the derivative filter > 0");
  }
  const AdmittanceParams& a = p.admittance;
  if (!(a.bandwidth > 0 && a.actuator_inertia >= 0 && a.actuator_admittance_inertia > 0 &&
        a.actuator_admittance_damping >= 0 && a.door_damping >= 0 && a.max_reference_error > 0)) {
    return Bad("admittance_bandwidth", a.bandwidth,
               "and the admittance inertias must be > 0, dampings >= 0");
  }
  if (std::string e = CheckInverseActuatorModelParams(p.actuator); !e.empty()) return e;
  if (std::string e = CheckCollisionRenderingParams(p.collision); !e.empty()) return e;
  if (!(p.torque_limit > 0)) return Bad("torque_limit", p.torque_limit, "must be > 0");
  return {};
}

ImpedanceController::ImpedanceController(const door_model::SwingDoorModel& model,
                                         const ImpedanceControllerParams& params,
                                         const UserProfile& profile)
    : model_(model),
      params_(params),
      profile_(profile),
      feed_forward_(model, params.feed_forward),
      impedance_(params.impedance, model.inertia(), params.feed_forward.inertia_compensation,
                 params.torque_limit),
      actuator_(params.actuator),
      collision_(params.collision) {}

void ImpedanceController::Reset() {
  impedance_.Reset();
  have_error_ = false;
  error_rate_ = 0.0;
  have_reference_ = false;
  last_command_ = 0.0;
}

void ImpedanceController::SetScheme(Scheme scheme) {
  if (scheme == params_.scheme) return;
  params_.scheme = scheme;
  have_error_ = false;
  error_rate_ = 0.0;
  have_reference_ = false;
}

double ImpedanceController::ForceFeedback(double desired, const ControllerInput& in) {
  if (!in.measured_actuator_torque) {
    have_error_ = false;
    error_rate_ = 0.0;
    return desired;
  }
  const ForceFeedbackParams& f = params_.force_feedback;
  const double error = desired - *in.measured_actuator_torque;
  if (have_error_ && in.dt > 0) {
    const double raw = (error - previous_error_) / in.dt;
    error_rate_ += in.dt / (f.derivative_filter + in.dt) * (raw - error_rate_);
  }
  have_error_ = true;
  previous_error_ = error;
  return desired + f.kp * error + f.kd * error_rate_;
}

double ImpedanceController::PositionBased(double admittance_torque, const ControllerInput& in,
                                          bool acceleration_ff) {
  const AdmittanceParams& a = params_.admittance;
  const DoorState& s = in.state;
  const bool observer = !acceleration_ff;
  const double inertia =
      observer ? profile_.relative_mass * model_.inertia() : a.actuator_admittance_inertia;
  const double damping = observer ? a.door_damping : a.actuator_admittance_damping;
  if (!have_reference_) {
    have_reference_ = true;
    reference_position_ = s.position;
    reference_velocity_ = s.velocity;
  }
  const double reference_acceleration =
      (admittance_torque - damping * reference_velocity_) / inertia;
  reference_velocity_ += in.dt * reference_acceleration;
  reference_position_ += in.dt * reference_velocity_;
  reference_position_ = std::clamp(reference_position_, s.position - a.max_reference_error,
                                   s.position + a.max_reference_error);
  const double kp = a.bandwidth * a.bandwidth;
  const double kd = 2.0 * a.bandwidth;
  double command = model_.inertia() * (kp * (reference_position_ - s.position) +
                                       kd * (reference_velocity_ - s.velocity)) -
                   model_.GravityTorque(s.position, s.inclination);
  if (acceleration_ff) command += a.actuator_inertia * reference_acceleration;
  return command;
}

ControllerOutput ImpedanceController::Step(const ControllerInput& in) {
  ControllerOutput out;
  out.feed_forward = feed_forward_.Torque(in.state);
  out.impedance = impedance_.Step(in.state, in.obstacle_position, profile_, in.dt);
  out.collision =
      collision_.Torque(in.obstacle, in.state.velocity, in.external_torque, params_.torque_limit);
  out.desired_torque = out.impedance.Total() + out.feed_forward.Total() + out.collision;

  double command = out.desired_torque;
  // While the door stop acts, the position-based schemes leave the door to it as the torque
  // schemes do (tau_c = tau_r): fed through the admittance as well, the stop's torque came
  // out about twice over and its rebound brake drove the reference into a limit cycle. The
  // admittance restarts from the door's own state once the stop has let go.
  const bool position_based = params_.scheme == Scheme::kPositionBasedForceFeedback ||
                              params_.scheme == Scheme::kPositionBasedForceObserver;
  if (position_based && (out.impedance.stop != 0.0 || out.collision != 0.0)) {
    have_reference_ = false;
  } else {
    switch (params_.scheme) {
      case Scheme::kOpenLoopForce:
        break;
      case Scheme::kForceFeedbackPd:
        command = ForceFeedback(out.desired_torque, in);
        break;
      case Scheme::kPositionBasedForceFeedback: {
        // tau_a = tau_c holds for the ideal torque drive when no force sensor is fitted.
        const double measured = in.measured_actuator_torque.value_or(last_command_);
        command = PositionBased(out.desired_torque - measured, in, true);
        break;
      }
      case Scheme::kPositionBasedForceObserver: {
        const double imp = out.impedance.Total() - out.impedance.mass;
        command = PositionBased(imp + in.external_torque, in, false);
        break;
      }
    }
  }
  out.reference_position = have_reference_ ? reference_position_ : in.state.position;
  const double limit = params_.torque_limit;
  // The door stop's full brake wins over every other share of the command (5.2.4.3).
  out.full_brake = impedance_.stop().full_brake();
  if (out.full_brake) command = -limit;
  out.torque = std::clamp(command, -limit, limit);
  out.saturated = out.full_brake || out.torque != command;
  last_command_ = out.torque;
  out.expected_current = actuator_.Current(out.torque, in.state.position, in.state.velocity);
  return out;
}

}  // namespace activedoor::impedance_control
