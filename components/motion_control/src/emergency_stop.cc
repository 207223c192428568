#include "activedoor/motion_control/emergency_stop.h"

#include <cmath>

namespace activedoor::motion_control {

std::string ValidateParams(const EmergencyStopParams& p) {
  if (!(p.torque_limit > 0.0) || !std::isfinite(p.torque_limit)) {
    return "torque_limit = " + std::to_string(p.torque_limit) + " N m: must be positive";
  }
  if (!(p.standstill_speed > 0.0) || !std::isfinite(p.standstill_speed)) {
    return "standstill_speed = " + std::to_string(p.standstill_speed) + " rad/s: must be positive";
  }
  return {};
}

EmergencyStop::EmergencyStop(const EmergencyStopParams& params) : params_(params) {}

EmergencyCommand EmergencyStop::Update(double velocity) {
  if (!braking_ && std::abs(velocity) < params_.standstill_speed) braking_ = true;
  if (braking_) return {.brake = true, .torque = 0.0};
  return {.brake = false, .torque = velocity > 0.0 ? -params_.torque_limit : params_.torque_limit};
}

}  // namespace activedoor::motion_control
