// hal.door_hal: bridges the door's CAN ECUs to the topics and is the last safety gate before
// the drives.
//
// Every control period (1 ms by default) it drains the bus without blocking, E2E-checks every
// known frame (DoorSensor_Fast, DoorSensor_Slow, DriveN_Feedback), publishes sensor_frame
// (valid_mask: a signal's bit is set while its frame is E2E VALID, fresh and the node flags it
// valid) and actuator_status, runs the SafetyGate on the actuator_command that door_mode's
// active law selects (CommandSelector: the newest command of each source is kept; a fresh
// command of the other source is rejected as GATE_BLOCKED_MODE) and sends DriveN_Command for
// every joint. Faults on the health topic name the frame and why
// (E2E state left VALID, decode error, drive fault, send error). On deactivate it sends zero
// torque with the brake engaged.
//
// Receive path, per frame of a known id: shape first (the CAN / CAN FD format and the length
// the database declares; a wrong one is an E2E error and the bytes are not read), then the E2E
// check, then decoding of a released frame. A frame that fails any step invalidates every
// signal it carries (its valid_mask bits drop; a drive's undecodable feedback counts as a
// drive fault and is reported as such, not as a fault code). Rejections are logged once per
// cause and then at most once per second with a count (reject_log.h).
//
// Stale or INVALID sensor data (DoorSensor_Fast, DriveN_Feedback) blocks the gate and faults
// in the same cycle it is detected: silence or corruption of the 1 ms frames gives zero torque,
// brake and the fault in the 2nd control cycle after the last good frame (sensor_timeout 1.5
// ms; the E2E window turns VALID into INVALID on the 2nd bad frame).
//
// The door lock: DoorLock_Status -> sensor_frame.latch_state (SENSOR_LATCH while the status is
// E2E VALID and fresh, else LATCH_UNKNOWN; Cinching reads PRE_LATCH: the door is held in the
// first stage while the cinch pulls it in) and handle_pulled (SENSOR_HANDLE); door_mode's
// lock_request -> DoorLock_Command every 20 ms and at once on a change. The remote control:
// RemoteControl_Buttons, E2E-checked -> user_command, one sample per button edge (see
// button_events.h); held push buttons are released when the frame stops being valid.
// DriveN_Feedback's force sensor -> sensor_frame.actuator_force (SENSOR_ACTUATOR_FORCE).
//
// Faults: 1 DoorSensor_Fast, 2 DoorSensor_Slow, 3/4 Drive1/2_Feedback invalid, 5/6 drive
// 1/2 reports a fault, 7 CAN send/receive error, 8 command stale, 9 DoorLock_Status invalid
// (from start-up if door_lock is set, else once it was valid), 10 RemoteControl_Buttons
// invalid after it was valid once (the remote control is optional), 11 Ultrasonic_Distance
// invalid after it was valid once, 12 the ultrasonic array reports Blind or Fault, 13 command
// source lost (door_mode stale or its writer gone: the control ECU died or stalls).
//
// The CAN controller (error events from the bus; SocketCAN delivers them as error frames):
//   error-passive   still on the bus: logged once when entered and once when back to
//                   error-active, no fault (frames still flow; if they stop or go bad, the E2E
//                   checks and timeouts above act as for any sender)
//   bus-off         fault 7 "bus-off"; nothing is sent (the drives' 5 ms command timeout puts
//                   them in safe torque off, the hal's gate blocks on the stale sensors), and
//                   can::BusOffPolicy restarts the controller (CanBus::RestartController:
//                   rtnetlink on SocketCAN) after a backoff of 50 ms doubling to 1 s
//   restarted       the controller confirms: fault 7 clears, sending resumes; the receivers
//                   re-validate through their E2E windows before the gate passes torque again
//   gave up         after 5 restarts each followed by another bus-off (or not confirmed):
//                   fault 7 "bus lost", stays until the hal is configured again
//
// Recovery. Faults 1..7 and 9..12 last as long as their cause: they clear with the first valid
// frame (the state machine's latched SAFE_STATE keeps the door safe meanwhile). Faults 8 and
// 13 latch the command path (command_path_latch.h): the loss of the control ECU must not end
// with whichever sample arrives next. While latched the door counts as in SAFE_STATE: no law,
// zero torque and brake, lock request NONE, actuator_status FAULT with GATE_BLOCKED_STALE_INPUT.
// They clear together, only with a fresh door_mode: at once when it selects no law (SAFE_STATE;
// the state machine's reset then leads out), or after command_recovery_time of fresh commands
// from the law it selects. A restarted control ECU's state machine starts in SAFE_STATE, so it
// clears them, resets to READY, and impedance control's commands pass again.
//
// The ultrasonic array (optional; parameter `ultrasonic`): Ultrasonic_Distance, E2E-checked
// (a 20 ms frame: stale after slow_frame_timeout_cycles) -> obstacle_set on every released
// frame: one SHAPE_SPHERE per channel with an echo while the array's status is Ok or Degraded
// (source SOURCE_ULTRASONIC, id = channel 1..4, confidence 1 / 0.5), centred on the sensor's
// axis at the echo distance, in the car frame of thesis Tab. B.1 (x rearward, y right, z up;
// the frame the sim and door model use) at the potentiometer angle of the newest DoorSensor_Fast,
// radius = the cone's half-width there, bounded (devices/ultrasonic_array.h). Without a valid
// angle, or with Blind/Fault, the set is empty. Once the frame was valid, an invalid or stale
// frame publishes an empty set every 20 ms and faults (11); neither blocks the gate (the
// state machine tolerates hal:11 and hal:12).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/can/bus_off_policy.h"
#include "activedoor/can/can_bus.h"
#include "activedoor/can/database.h"
#include "activedoor/can/error_event.h"
#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/devices/ultrasonic.h"
#include "activedoor/devices/ultrasonic_array.h"
#include "activedoor/gate/actuator_gate.h"
#include "activedoor/hal/can_bus_parameters.h"
#include "activedoor/hal/latency_histogram.h"
#include "activedoor/hal/reject_log.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/user_command.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::hal {

class DoorHal final : public runtime::Component {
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
  // Fault bookkeeping of one received message: a fault is reported when the message stops
  // being valid (after it was valid once, or when it never became valid after start-up) and
  // cleared when it is valid again.
  struct Watch {
    std::uint32_t code = 0;
    bool required = true;  // false: no fault while it never was valid (optional device)
    bool faulted = false;
    bool ever_valid = false;
    can::E2eStatus last_bad = can::E2eStatus::kOk;
    can::E2eStatus reported_bad = can::E2eStatus::kOk;  // last_bad when the fault was reported
    // The last released frame decoded: its signals may be used. A frame that fails to decode
    // (or is malformed) invalidates every signal it carries until the next one decodes.
    bool decoded = false;
    std::string reject_cause{};   // cause of the current run of rejected frames, "" if none
    std::string reject_detail{};  // the first rejection of that run, for health
  };

  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;
  runtime::Status OnDeactivate() override;
  void Cycle();
  void OnCommand(const msg::ActuatorCommand& command);
  void Drain(std::int64_t now_ns);
  void OnControllerEvent(const can::ErrorEvent& event, std::int64_t now_ns);
  void WatchBusOff(std::int64_t now_ns);
  void OnFrame(const can::Frame& frame, std::int64_t now_ns);
  void WatchReceiver(const devices::ProtectedReceiver& rx, Watch& watch, std::int64_t now_ns);
  void CheckFrame(devices::ProtectedReceiver& rx, Watch& watch, const can::Frame& frame,
                  std::int64_t now_ns, bool& released);
  // A frame of `message` rejected for `cause` (malformed, undecodable): its signals are
  // invalid; the log line is rate-limited per cause, the fault reported once per run of a cause.
  void Rejected(const can::Message& message, Watch& watch, const std::string& cause,
                const std::string& detail, std::int64_t now_ns);
  // The released frame decoded: its signals are valid again, a decode fault clears.
  void Decoded(Watch& watch);
  void PublishSensorFrame(std::int64_t now_ns);
  void SendCommands(const gate::GateOutput& out);
  void SendLockCommand(std::int64_t now_ns);
  void OnButtons(const devices::RemoteButtons& buttons);
  void ReleaseHeldButtons();
  void OnUltrasonic(const can::Frame& frame, std::int64_t now_ns);
  void PublishObstacles(const devices::UltrasonicDistances* distances, std::int64_t now_ns);
  void WatchUltrasonic(std::int64_t now_ns);
  runtime::Status ConfigurePeripherals();
  runtime::Status ConfigureUltrasonic();

  CanBusParameters can_bus_{*this};
  runtime::Parameter<std::int64_t> joints_{*this,
                                           {.name = "joints",
                                            .default_value = std::int64_t{1},
                                            .min = 1.0,
                                            .max = 2.0,
                                            .description = "actuated joints (drives) of the door"}};
  runtime::Parameter<std::int64_t> control_period_us_{
      *this,
      {.name = "control_period",
       .unit = "us",
       .default_value = std::int64_t{1000},
       .min = 100.0,
       .max = 100000.0,
       .description = "period of bus drain, gate and drive commands"}};
  runtime::Parameter<double> torque_limit_{
      *this,
      {.name = "torque_limit",
       .unit = "Nm",
       .default_value = 50.0,
       .min = 0.1,
       .max = 150.0,
       .description = "saturation of the torque sent to each drive"}};
  runtime::Parameter<double> rate_limit_{
      *this,
      {.name = "rate_limit",
       .unit = "Nm/s",
       .default_value = 2000.0,
       .min = 1.0,
       .max = 1.0e6,
       .description = "maximum change of the torque sent to each drive"}};
  runtime::Parameter<double> command_timeout_ms_{
      *this,
      {.name = "command_timeout",
       .unit = "ms",
       .default_value = 10.0,
       .min = 1.0,
       .max = 1000.0,
       .description = "an actuator command older than this gives zero torque and brake"}};
  // The state machine publishes door_mode on every change and every 100 ms (reliable): three
  // heartbeats without one means it is gone, long before anybody would trust its mode again.
  runtime::Parameter<double> door_mode_timeout_ms_{
      *this,
      {.name = "door_mode_timeout",
       .unit = "ms",
       .default_value = 300.0,
       .min = 1.0,
       .max = 10000.0,
       .description = "a door_mode older than this (or without a writer) is lost: the door "
                      "counts as in SAFE_STATE, fault 13, until the command path recovers"}};
  runtime::Parameter<double> command_recovery_time_ms_{
      *this,
      {.name = "command_recovery_time",
       .unit = "ms",
       .default_value = 20.0,
       .min = 0.0,
       .max = 1000.0,
       .description = "after a lost command path (faults 8, 13): fresh commands of the selected "
                      "law for this long before the gate passes them (SAFE_STATE clears at once)"}};
  // Stale sensor data must reach the safe state within 2 control cycles: with 1 ms frames a
  // 1.5 ms timeout holds the last value over one lost frame and blocks on the second.
  runtime::Parameter<double> sensor_timeout_ms_{
      *this,
      {.name = "sensor_timeout",
       .unit = "ms",
       .default_value = 1.5,
       .min = 0.1,
       .max = 1000.0,
       .description = "DoorSensor_Fast and DriveN_Feedback older than this are stale: zero "
                      "torque, brake, fault; at least their cycle time"}};
  runtime::Parameter<std::int64_t> slow_timeout_cycles_{
      *this,
      {.name = "slow_frame_timeout_cycles",
       .default_value = std::int64_t{3},
       .min = 1.0,
       .max = 100.0,
       .description = "DoorSensor_Slow, DoorLock_Status and RemoteControl_Buttons are stale "
                      "after this many of their cycle times (20 or 100 ms)"}};
  runtime::Parameter<bool> door_lock_{
      *this,
      {.name = "door_lock",
       .default_value = true,
       .description = "a door lock is on the bus: no DoorLock_Status after start-up is a fault"}};
  runtime::Parameter<bool> ultrasonic_{
      *this,
      {.name = "ultrasonic",
       .default_value = true,
       .description = "decode Ultrasonic_Distance and publish obstacle_set (optional device: "
                      "no fault while it never sent); false: its frames are ignored"}};
  runtime::Parameter<std::string> ultrasonic_mounts_{
      *this,
      {.name = "ultrasonic_mounts",
       .unit = "m",
       .default_value = devices::DefaultUltrasonicMountsText(),
       .description = "x y z of channels 1..4 in the door frame (origin lower hinge point, car "
                      "axes with the door closed), 12 numbers"}};
  runtime::Parameter<std::string> ultrasonic_axes_{
      *this,
      {.name = "ultrasonic_axes",
       .default_value = devices::DefaultUltrasonicAxesText(),
       .description = "look direction of channels 1..4 in the door frame, 12 numbers"}};
  runtime::Parameter<std::string> hinge_axis_{
      *this,
      {.name = "hinge_axis",
       .unit = "m",
       .default_value = devices::DefaultHingeAxisText(),
       .description = "lower and upper hinge point in the car frame (Tab. B.1), 6 numbers"}};
  runtime::Parameter<double> ultrasonic_half_angle_{
      *this,
      {.name = "ultrasonic_cone_half_angle",
       .unit = "rad",
       .default_value = devices::UltrasonicCone{}.half_angle,
       .min = 0.01,
       .max = 1.4,
       .description = "half opening angle of a sensor's cone: sphere radius d tan(angle)"}};
  runtime::Parameter<double> ultrasonic_min_radius_{
      *this,
      {.name = "ultrasonic_min_radius",
       .unit = "m",
       .default_value = devices::UltrasonicCone{}.min_radius,
       .min = 0.0,
       .max = 1.0,
       .description = "smallest radius of an ultrasonic obstacle sphere"}};
  runtime::Parameter<double> ultrasonic_max_radius_{
      *this,
      {.name = "ultrasonic_max_radius",
       .unit = "m",
       .default_value = devices::UltrasonicCone{}.max_radius,
       .min = 0.0,
       .max = 2.0,
       .description = "largest radius of an ultrasonic obstacle sphere"}};
  runtime::Parameter<std::string> allowed_modes_{
      *this,
      {.name = "allowed_modes",
       // READY: impedance control's notch holds the door; EMERGENCY_STOP: the bang-bang
       // stop needs torque. SAFE_STATE is never allowed by default.
       .default_value = std::string("READY,AUTO_OPEN,AUTO_CLOSE,AUTO_PUSH_OPEN,AUTO_PUSH_CLOSE,"
                                    "PUSH_STOP,REGULAR_STOP,EMERGENCY_STOP,HAND_MODE"),
       .description = "door modes (DoorModeState without MODE_) in which the drives may be "
                      "energised, comma-separated"}};

  runtime::Input<msg::ActuatorCommand> command_{
      *this, "actuator_command", "control",
      [this](const msg::ActuatorCommand& c) { OnCommand(c); }};
  runtime::Input<msg::DoorMode> door_mode_{
      *this, "door_mode", "state",
      [this](const msg::DoorMode&) { door_mode_writer_lost_ = false; }};
  runtime::Output<msg::SensorFrame> sensor_frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::ActuatorStatus> status_{*this, "actuator_status", "control"};
  runtime::Output<msg::UserCommand> user_command_{*this, "user_command", "command"};
  runtime::Output<msg::ObstacleSet> obstacle_set_{*this, "obstacle_set", "control"};
  runtime::Timer cycle_{*this, "cycle", std::chrono::milliseconds(1), [this] { Cycle(); }};

  struct Drive {
    devices::DriveCommandEncoder encoder;
    devices::DriveFeedbackDecoder decoder;
    devices::ProtectedReceiver receiver;
    devices::DriveFeedback feedback;
    Watch watch;
  };
  std::unique_ptr<can::Database> database_;
  std::unique_ptr<can::CanBus> bus_;
  std::vector<Drive> drives_;
  std::optional<devices::SensorNodeFastCodec> fast_codec_;
  std::optional<devices::SensorNodeSlowCodec> slow_codec_;
  std::optional<devices::ProtectedReceiver> fast_rx_;
  std::optional<devices::ProtectedReceiver> slow_rx_;
  std::optional<gate::ActuatorGate> gate_;
  can::BusOffPolicy bus_off_;
  bool error_passive_ = false;  // the controller reported error-passive, not yet active again
  bool door_mode_writer_lost_ = false;  // since the last door_mode sample
  LatencyHistogram command_age_;
  RejectLog reject_log_;
  std::optional<devices::DoorLockStatusCodec> lock_status_codec_;
  std::optional<devices::DoorLockCommandCodec> lock_command_codec_;
  std::optional<devices::ProtectedReceiver> lock_rx_;
  std::optional<devices::RemoteButtonsCodec> buttons_codec_;
  std::optional<devices::ProtectedReceiver> buttons_rx_;
  Watch lock_watch_{.code = kFaultDoorLock};
  Watch buttons_watch_{.code = kFaultButtons, .required = false};
  std::optional<devices::UltrasonicCodec> ultrasonic_codec_;
  std::optional<devices::ProtectedReceiver> ultrasonic_rx_;
  std::optional<devices::UltrasonicArrayGeometry> ultrasonic_geometry_;
  Watch ultrasonic_watch_{.code = kFaultUltrasonic, .required = false};
  std::int64_t obstacles_sent_ns_ = 0;
  msg::ObstacleSet obstacles_;
  devices::DoorLockStatus lock_status_;
  devices::RemoteButtons buttons_;  // as last published (all released before the first frame)
  std::optional<msg::LockRequest> lock_request_sent_;
  std::int64_t lock_command_sent_ns_ = 0;
  msg::UserCommand user_sample_;
  Watch fast_watch_{.code = kFaultSensorFast};
  Watch slow_watch_{.code = kFaultSensorSlow};
  std::int64_t activated_ns_ = 0;
  devices::SensorNodeFast fast_;
  devices::SensorNodeSlow slow_;
  msg::SensorFrame frame_;
  msg::ActuatorStatus status_sample_;
};

}  // namespace activedoor::hal
