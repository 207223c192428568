// The emergency stop of thesis 5.2.3.4: a bang-bang law that applies the full torque against
// the motion until the door is (nearly) at rest, then engages the brake. With the torque limit
// tau_max alone decelerating the door the braking distance is v^2 / (2 tau_max / J); the
// hinge friction shortens it. Once braking it stays braking until Reset(), so noise on the
// velocity around the standstill threshold cannot flip it back to torque.
#pragma once

#include <string>

namespace activedoor::motion_control {

struct EmergencyStopParams {
  double torque_limit = 50.0;      // [N m] the decelerating torque
  double standstill_speed = 0.02;  // [rad/s] below this |phidot| the brake takes over
};

std::string ValidateParams(const EmergencyStopParams& params);

struct EmergencyCommand {
  bool brake = false;   // true: engage the brake (ACTUATOR_MODE_BRAKE), torque 0
  double torque = 0.0;  // [N m] while not braking: -sign(phidot) torque_limit
};

class EmergencyStop {
 public:
  explicit EmergencyStop(const EmergencyStopParams& params = {});

  EmergencyCommand Update(double velocity);
  void Reset() { braking_ = false; }
  bool braking() const { return braking_; }
  const EmergencyStopParams& params() const { return params_; }

 private:
  EmergencyStopParams params_;
  bool braking_ = false;
};

}  // namespace activedoor::motion_control
