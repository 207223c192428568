// The parameters of the hal's device table: how many drives, which optional devices, and when a
// device's data is stale. Declared once on the hal component.
#pragma once

#include <cstdint>

#include "activedoor/runtime/ports.h"

namespace activedoor::hal {

class DeviceParameters {
 public:
  explicit DeviceParameters(runtime::Component& owner);

  int joints() const { return static_cast<int>(joints_.value()); }
  // [ns] DoorSensor_Fast and DriveN_Feedback.
  std::int64_t sensor_timeout_ns() const {
    return static_cast<std::int64_t>(sensor_timeout_ms_ * 1e6);
  }
  // DoorSensor_Slow, DoorLock_Status, RemoteControl_Buttons, Ultrasonic_Distance.
  int slow_timeout_cycles() const { return static_cast<int>(slow_timeout_cycles_.value()); }
  bool door_lock() const { return door_lock_; }
  bool ultrasonic() const { return ultrasonic_; }

 private:
  runtime::Parameter<std::int64_t> joints_;
  runtime::Parameter<double> sensor_timeout_ms_;
  runtime::Parameter<std::int64_t> slow_timeout_cycles_;
  runtime::Parameter<bool> door_lock_;
  runtime::Parameter<bool> ultrasonic_;
};

}  // namespace activedoor::hal
