// The hal's device values as topic samples: sensor_frame, actuator_status, ultrasonic_ranges,
// and the door lock's enums both ways. Pure mapping, no state.
#pragma once

#include <cstdint>
#include <vector>

#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/devices/ultrasonic.h"
#include "activedoor/gate/actuator_gate.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/ultrasonic_ranges.h"

namespace activedoor::hal {

// Cinching reads PRE_LATCH: the first stage holds the door while the cinch pulls it in.
msg::LatchState ToLatchState(devices::LatchPosition latch);
devices::LockRequestCode ToLockRequest(msg::LockRequest request);

// Each device's newest value and whether it may be used (its channel is usable()).
struct SensorValues {
  devices::SensorNodeFast fast;
  bool fast_usable = false;
  devices::SensorNodeSlow slow;
  bool slow_usable = false;
  devices::DoorLockStatus lock;
  bool lock_usable = false;
  std::vector<devices::DriveFeedback> drives;  // per joint
  bool drives_usable = false;                  // every drive's
};

// valid_mask: a signal's bit is set while its device is usable and the node flags it valid;
// latch_state is LATCH_UNKNOWN and handle_pulled false while the lock is not usable.
void FillSensorFrame(const SensorValues& values, msg::SensorFrame& out);
// The gate's verdict with the drives' measurements; `drive_fault_code` the first drive's
// reported code (0: none).
void FillActuatorStatus(const gate::ActuatorGate::Output& gated,
                        const std::vector<devices::DriveFeedback>& drives,
                        std::uint32_t gate_rejections, std::uint32_t drive_fault_code,
                        msg::ActuatorStatus& out);
// `distances` of a decoded frame, or nullptr: invalid ranges (no echoes).
void FillRanges(const devices::UltrasonicDistances* distances, msg::UltrasonicRanges& out);

}  // namespace activedoor::hal
