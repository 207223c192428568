#include "activedoor/motion_control/motion_controller.h"

#include <algorithm>
#include <cmath>

namespace activedoor::motion_control {

namespace {
bool Positive(double x) { return x > 0.0 && std::isfinite(x); }
}  // namespace

std::string ValidateParams(const MotionControllerParams& p) {
  if (!Positive(p.kp)) return "kp = " + std::to_string(p.kp) + " 1/s^2: must be positive";
  if (!Positive(p.torque_limit)) {
    return "torque_limit = " + std::to_string(p.torque_limit) + " N m: must be positive";
  }
  if (!(p.friction_compensation >= 0.0 && p.friction_compensation <= 2.0)) {
    return "friction_compensation = " + std::to_string(p.friction_compensation) +
           ": must lie in [0, 2]";
  }
  if (!Positive(p.friction_speed_band)) {
    return "friction_speed_band = " + std::to_string(p.friction_speed_band) +
           " rad/s: must be positive";
  }
  return {};
}

MotionController::MotionController(const door_model::SwingDoorModel& model,
                                   const MotionControllerParams& params)
    : model_(model), params_(params), kd_(2.0 * std::sqrt(params.kp)) {}

ControlTorque MotionController::Compute(const ReferenceState& ref, const DoorFeedback& door) const {
  ControlTorque out;
  out.position_error = ref.position - door.position;
  out.commanded_acceleration =
      ref.acceleration + params_.kp * out.position_error + kd_ * (ref.velocity - door.velocity);
  const double friction_direction =
      std::clamp(ref.velocity / params_.friction_speed_band, -1.0, 1.0);
  out.unsaturated =
      model_.inertia() * out.commanded_acceleration -
      model_.GravityTorque(door.position, door.inclination) +
      params_.friction_compensation * model_.params().hinge_friction * friction_direction;
  out.torque = std::clamp(out.unsaturated, -params_.torque_limit, params_.torque_limit);
  out.saturated = out.torque != out.unsaturated;
  return out;
}

}  // namespace activedoor::motion_control
