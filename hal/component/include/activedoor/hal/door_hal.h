// hal.door_hal: bridges the door's CAN devices to the topics and is the last safety gate before
// the drives. Every control period (1 ms by default) it drains the bus without blocking, hands
// each frame to the device channel of its id (device_channel.h: shape, E2E check, decoding,
// freshness, fault), publishes sensor_frame, runs the actuator gate (hal/gate), sends
// DriveN_Command for every joint and publishes actuator_status. On deactivate it sends zero
// torque with the brake engaged.
//
// The channel table (AddChannels), each row's fault while it is invalid, and what it feeds:
//   DoorSensor_Fast        1  sensor_frame angle, accelerometer, touch; blocks the gate
//   DoorSensor_Slow        2  sensor_frame inclination
//   DriveN_Feedback      3/4  encoder, current, speed, force, actuator_status; blocks the gate;
//                             the drive's own fault is 5/6 (drive_channel.h)
//   DoorLock_Status        9  latch_state, handle_pulled; required if door_lock, else once valid
//   RemoteControl_Buttons 10  user_command per button edge (button_events.h), held buttons
//                             released when it stops being valid; optional
//   Ultrasonic_Distance   11  ultrasonic_ranges per released frame, invalid ones every 20 ms
//                             once it was valid and is not; optional; Blind or Fault: fault 12
//                             (perception.obstacle_detection makes obstacle_set of the ranges)
// Stale or INVALID DoorSensor_Fast or DriveN_Feedback blocks the gate in the cycle it is
// detected: silence or corruption of the 1 ms frames gives zero torque, brake and the fault in
// the 2nd control cycle after the last good frame (sensor_timeout 1.5 ms; the E2E window turns
// VALID into INVALID on the 2nd bad frame). Also: 7 the CAN bus (bus_supervisor.h), 8 command
// stale and 13 command source lost (actuator_gate.h).
//
// Recovery. Faults 1..7 and 9..12 last as long as their cause (the state machine's latched
// SAFE_STATE keeps the door safe meanwhile). Faults 8 and 13 latch the command path: the door
// counts as in SAFE_STATE (zero torque, brake, lock request NONE, actuator_status FAULT) until
// a fresh door_mode without a law, or command_recovery_time of fresh commands of its law.
// door_mode's lock_request goes out as DoorLock_Command (lock_command_schedule.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/devices/ultrasonic.h"
#include "activedoor/gate/actuator_gate.h"
#include "activedoor/hal/bus_supervisor.h"
#include "activedoor/hal/button_events.h"
#include "activedoor/hal/can_bus_parameters.h"
#include "activedoor/hal/device_channel.h"
#include "activedoor/hal/device_parameters.h"
#include "activedoor/hal/drive_channel.h"
#include "activedoor/hal/gate_parameters.h"
#include "activedoor/hal/latency_histogram.h"
#include "activedoor/hal/lock_command_schedule.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/ultrasonic_ranges.h"
#include "activedoor/msg/user_command.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::hal {

class DoorHal final : public runtime::Component, private HealthSink {
 public:
  explicit DoorHal(runtime::ComponentContext context);
  ~DoorHal() override;
  DoorHal(const DoorHal&) = delete;
  DoorHal& operator=(const DoorHal&) = delete;
  DoorHal(DoorHal&&) = delete;
  DoorHal& operator=(DoorHal&&) = delete;

  enum FaultCode : std::uint32_t {
    kFaultSensorFast = 1,
    kFaultSensorSlow = 2,
    kFaultDrive1Feedback = 3,
    kFaultDrive2Feedback = 4,
    kFaultDrive1 = 5,
    kFaultDrive2 = 6,
    kFaultBus = 7,
    kFaultCommandStale = 8,
    kFaultDoorLock = 9,
    kFaultButtons = 10,
    kFaultUltrasonic = 11,
    kFaultUltrasonicStatus = 12,
    kFaultCommandSourceLost = 13,
  };

 private:
  // Everything OnConfigure builds from the parameters and the database; rebuilt as a whole.
  struct Setup {
    std::unique_ptr<can::Database> database;
    std::optional<BusSupervisor> bus;
    ChannelTable channels;  // every received message, in the order they are watched
    CodecChannel<devices::SensorNodeFastCodec, devices::SensorNodeFast>* fast = nullptr;
    CodecChannel<devices::SensorNodeSlowCodec, devices::SensorNodeSlow>* slow = nullptr;
    CodecChannel<devices::DoorLockStatusCodec, devices::DoorLockStatus>* lock = nullptr;
    const DeviceChannel* ultrasonic = nullptr;  // nullptr: parameter ultrasonic false
    std::vector<DriveChannel> drives;
    std::optional<devices::DoorLockCommandCodec> lock_command;
    std::optional<gate::ActuatorGate> gate;
  };
  // What one activation remembers; each activation starts from a fresh one.
  struct Session {
    std::int64_t activated_ns = 0;
    bool door_mode_writer_lost = false;  // since the last door_mode sample
    ButtonTracker buttons{};
    LockCommandSchedule lock_schedule{0, 0};  // timed by OnActivate
    std::int64_t ranges_sent_ns = 0;
  };

  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;
  runtime::Status OnDeactivate() override;
  runtime::Status AddChannels(Setup& s);
  void OnCommand(const msg::ActuatorCommand& command);
  void Cycle();
  void SendCommands(const gate::GateOutput& out);
  void SendLockCommand(std::int64_t now_ns);
  void PublishButtons(const std::vector<ButtonEvent>& events);
  void PublishRanges(const devices::UltrasonicDistances* distances, std::int64_t now_ns);

  // HealthSink
  void Report(std::uint32_t code, const std::string& text) override { ReportFault(code, text); }
  void Clear(std::uint32_t code) override { ClearFault(code); }
  runtime::Logger& log() override { return logger(); }
  RejectLog& rejects() override { return reject_log_; }

  CanBusParameters can_bus_{*this};
  DeviceParameters devices_{*this};
  GateParameters gate_parameters_{*this};
  runtime::Parameter<std::int64_t> control_period_us_{
      *this,
      {.name = "control_period",
       .unit = "us",
       .default_value = std::int64_t{1000},
       .min = 100.0,
       .max = 100000.0,
       .description = "period of bus drain, gate and drive commands"}};

  runtime::Input<msg::ActuatorCommand> command_{*this, "actuator_command", "control",
                                                [this](const auto& c) { OnCommand(c); }};
  runtime::Input<msg::DoorMode> door_mode_{
      *this, "door_mode", "state", [this](const auto&) { session_.door_mode_writer_lost = false; }};
  runtime::Output<msg::SensorFrame> sensor_frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::ActuatorStatus> status_{*this, "actuator_status", "control"};
  runtime::Output<msg::UserCommand> user_command_{*this, "user_command", "command"};
  runtime::Output<msg::UltrasonicRanges> ranges_{*this, "ultrasonic_ranges", "control"};
  runtime::Timer cycle_{*this, "cycle", std::chrono::milliseconds(1), [this] { Cycle(); }};

  Setup setup_;
  Session session_;
  LatencyHistogram command_age_;
  RejectLog reject_log_;
  msg::SensorFrame frame_;
  msg::ActuatorStatus status_sample_;
  msg::UserCommand user_sample_;
  msg::UltrasonicRanges ranges_sample_;
};

}  // namespace activedoor::hal
