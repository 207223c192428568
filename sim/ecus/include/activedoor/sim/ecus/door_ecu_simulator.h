// The simulated drive ECU (Drive1), sensor node, door lock and remote control of a 1-DOF swing
// door, as plain C++ on simulated time: what a real door puts on its CAN bus, computed from
// the SwingDoorPlant.
//
// Every Step(now, received) (one per step_ns, 1 ms):
//   1. Drive1_Command and DoorLock_Command frames among `received` are E2E-checked
//      (ProtectedReceiver) and decoded; the last released one holds (a lock request for three
//      of its 20 ms cycles). Once the last released command is command_timeout_ns old
//      (5 ms, the DBC's "safe torque off after 5 ms"; here at once, no ramp) the drive applies
//      zero torque, output stage off and holding brake engaged; a command with enable = 0
//      gives zero torque too, brake as commanded.
//   2. The plant advances by step_ns with the drive's torque tau_A at the hinge:
//        tau_A = enabled ? clamp(torque setpoint, +-max_torque) : 0
//      and, while the brake is engaged, a dry friction of brake_holding_torque that joins the
//      hinge's stick/slip (a door at rest stays at rest below it).
//   3. The door lock (DoorLockModel: latch from the plant, speed window, release, cinch) acts
//      on the request in force; a finished release unlatches the plant.
//   4. The sensors are sampled and DoorSensor_Fast + Drive1_Feedback are returned (every step),
//      DoorSensor_Slow every slow_period_ns, DoorLock_Status every lock_status_period_ns and on
//      a change, RemoteControl_Buttons every buttons_period_ns and on a change once SetButtons
//      was called (a change goes out at once, at most every 5 ms) (the receiver is then powered),
//      Ultrasonic_Distance every ultrasonic_period_ns once SetUltrasonicDistances was called;
//      all E2E-protected (alive counter, CRC). A sensor node fault (SetSensorNodeFault) drops or
//      corrupts the two sensor-node frames.
// The drive is an ideal rotary torque source behind a gear of `gear_ratio`:
//   motor angle = gear_ratio phi, encoder = floor(motor angle / (2 pi / 480)),
//   motor speed = gear_ratio phi_dot, motor current = tau_A / torque_per_amp,
//   actuator force = tau_A J(phi), J of the spindle geometry (5.7) (the force sensor of the
//   spindle actuator the DBC describes; sim/params/spindle_actuator.yaml's la, lc, lm).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/devices/door_lock.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/devices/ultrasonic.h"
#include "activedoor/runtime/result.h"
#include "activedoor/sim/ecus/door_lock_model.h"
#include "activedoor/sim/sensors/swing_door_sensors.h"
#include "activedoor/sim/spindle_kinematics.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/vehicle_inclination.h"

namespace activedoor::sim::ecus {

struct DoorEcuConfig {
  SwingDoorParams door;
  SwingDoorSensorParams sensors;
  VehicleInclination inclination;                   // [rad]
  double initial_angle = 0.35;                      // [rad] door at rest there at start
  bool initially_latched = false;                   // start closed in the main latch (angle 0)
  std::uint64_t seed = 1;                           // sensor noise
  std::int64_t step_ns = 1'000'000;                 // plant step per Step()
  std::int64_t slow_period_ns = 100'000'000;        // DoorSensor_Slow period
  std::int64_t command_timeout_ns = 5'000'000;      // safe torque off without a valid command
  double max_torque = 150.0;                        // [N m] setpoint limit of the drive
  double brake_holding_torque = 40.0;               // [N m] dry friction of the engaged brake
  double gear_ratio = 100.0;                        // motor turns per hinge turn
  double torque_per_amp = 5.0;                      // [N m/A] at the hinge
  double temperature = 30.0;                        // [degC] reported by drive and sensor node
  DoorLockParams lock;                              // speed window, release and cinch times
  std::int64_t lock_status_period_ns = 20'000'000;  // DoorLock_Status (DBC: 20 ms)
  std::int64_t buttons_period_ns = 20'000'000;      // RemoteControl_Buttons (DBC: 20 ms)
  std::int64_t ultrasonic_period_ns = 20'000'000;   // Ultrasonic_Distance (DBC: 20 ms)
  double spindle_la = 0.400;  // [m] hinge to the spindle's door joint (force sensor reading)
  double spindle_lc = 0.076;  // [m] hinge to the spindle's body joint
  double spindle_lm = 0.360;  // [m] spindle length with the door closed
  // false: a passive door without a drive ECU: no Drive1_Feedback on the bus, Drive1_Command
  // has no effect, no torque and no holding brake (the door moves under user and gravity).
  bool drive_fitted = true;
};

// What the simulated user does to the door, held until changed.
struct UserContact {
  double torque = 0.0;         // [N m] about the hinge, opening positive
  double contact_force = 0.0;  // [N] magnitude of the hand's force (touch sensor)
};

// A fault of the sensor node (DoorSensor_Fast and DoorSensor_Slow), for fault scenarios.
enum class SensorNodeFault {
  kNone,
  kSilent,  // sends nothing (unplugged, crashed)
  kBadCrc,  // sends every frame with a corrupted CRC byte (E2E ERROR at the receiver)
};
const char* ToString(SensorNodeFault fault);
// "none", "silent", "bad_crc"; nullopt for anything else.
std::optional<SensorNodeFault> ParseSensorNodeFault(std::string_view text);

// What the drive does this step (after the command timeout).
struct DriveOutput {
  bool enabled = false;
  bool brake_released = false;
  double torque = 0.0;  // [N m] tau_A
};

class DoorEcuSimulator {
 public:
  // Errors: a message or signal missing in `db`, invalid plant parameters.
  static runtime::Expected<DoorEcuSimulator> Create(can::Database db, const DoorEcuConfig& config);

  // One step at `now_ns` with the frames received since the last one; returns the frames to
  // send. Errors: a frame that could not be encoded (names the message).
  runtime::Expected<std::vector<can::Frame>> Step(std::int64_t now_ns,
                                                  std::span<const can::Frame> received);

  // The user's hand on the door from the next Step on.
  void SetUserContact(const UserContact& contact) { user_ = contact; }
  // The obstacles the door may touch in the next Step (their forces afterwards:
  // plant().contact_forces(), in this order).
  void SetObstacleContacts(std::vector<DoorContact> contacts) { contacts_ = std::move(contacts); }
  // Silences or corrupts the sensor node from the next Step on (kNone: back to normal; the
  // alive counter ran on meanwhile, so the receiver sees a counter jump, as after a restart).
  void SetSensorNodeFault(SensorNodeFault fault) { sensor_fault_ = fault; }
  SensorNodeFault sensor_node_fault() const { return sensor_fault_; }
  // The buttons held from the next Step on; the first call powers the remote control receiver
  // (RemoteControl_Buttons on the bus from then on).
  void SetButtons(const devices::RemoteButtons& buttons);
  // The distances the ultrasonic array measures from the next Step on; the first call powers
  // the array (Ultrasonic_Distance every ultrasonic_period_ns from then on).
  void SetUltrasonicDistances(const devices::UltrasonicDistances& distances) {
    ultrasonic_ = distances;
  }
  // Unpowers the array: no Ultrasonic_Distance from the next Step on.
  void PowerOffUltrasonic() { ultrasonic_.reset(); }

  // The door lock: its latch position, the last catch of the door (closing speed and whether
  // it was inside the lock's speed window) and the slams counted.
  const DoorLockModel& lock() const { return lock_; }
  // [rad/s] closing speed at which the lock last caught the door; nullopt: never.
  std::optional<double> last_latch_speed() const {
    return lock_.last_latch() ? std::optional<double>(lock_.last_latch()->speed) : std::nullopt;
  }
  // The newest released lock request and the number of DoorLock_Command frames not released.
  devices::LockRequestCode lock_request() const { return lock_request_; }
  std::uint64_t rejected_lock_commands() const { return rejected_lock_commands_; }

  const SwingDoorPlant& plant() const { return plant_; }
  const DriveOutput& drive() const { return drive_; }
  // The newest released command, if any (whether it still holds: drive()).
  const std::optional<devices::DriveCommand>& last_command() const { return command_; }
  // Frames of Drive1_Command that were received but not released (E2E) or not decodable.
  std::uint64_t rejected_commands() const { return rejected_commands_; }
  const can::Database& database() const { return *database_; }

 private:
  class Drive;
  // The codecs of the lock and the remote control.
  struct Peripherals {
    devices::DoorLockStatusCodec lock_status;
    devices::DoorLockCommandCodec lock_command;
    devices::ProtectedReceiver lock_rx;
    devices::RemoteButtonsCodec buttons;
    devices::UltrasonicCodec ultrasonic;
  };
  DoorEcuSimulator(std::unique_ptr<can::Database> database, const DoorEcuConfig& config,
                   SwingDoorPlant plant, Drive* drive, devices::DriveCommandDecoder decoder,
                   devices::ProtectedReceiver receiver, devices::DriveFeedbackEncoder feedback,
                   devices::SensorNodeFastCodec fast, devices::SensorNodeSlowCodec slow,
                   Peripherals peripherals, SpindleKinematics spindle);
  void Receive(std::int64_t now_ns, std::span<const can::Frame> received);
  void ReceiveLockCommand(std::int64_t now_ns, const can::Frame& frame);
  runtime::Status Send(std::int64_t now_ns, const SwingDoorReadings& r,
                       std::vector<can::Frame>& out);
  runtime::Status SendPeripherals(std::int64_t now_ns, std::vector<can::Frame>& out);

  std::unique_ptr<can::Database> database_;  // the codecs point into it
  DoorEcuConfig config_;
  SwingDoorPlant plant_;
  Drive* drive_model_;  // owned by plant_
  SwingDoorSensors sensors_;
  devices::DriveCommandDecoder decoder_;
  devices::ProtectedReceiver receiver_;
  devices::DriveFeedbackEncoder feedback_;
  devices::SensorNodeFastCodec fast_;
  devices::SensorNodeSlowCodec slow_;
  Peripherals peripherals_;
  SpindleKinematics spindle_;
  DoorLockModel lock_;
  devices::LockRequestCode lock_request_ = devices::LockRequestCode::kNone;
  std::optional<std::int64_t> lock_request_ns_;
  std::optional<std::int64_t> last_lock_status_ns_;
  std::optional<devices::DoorLockStatus> last_lock_status_;
  std::uint64_t rejected_lock_commands_ = 0;
  std::optional<devices::RemoteButtons> buttons_;  // nullopt: receiver not powered
  std::optional<devices::RemoteButtons> last_buttons_sent_;
  std::optional<std::int64_t> last_buttons_ns_;
  std::optional<devices::UltrasonicDistances> ultrasonic_;  // nullopt: array not powered
  std::optional<std::int64_t> last_ultrasonic_ns_;
  std::optional<devices::DriveCommand> command_;
  std::optional<std::int64_t> command_ns_;
  std::optional<std::int64_t> last_slow_ns_;
  DriveOutput drive_;
  UserContact user_;
  std::vector<DoorContact> contacts_;
  SensorNodeFault sensor_fault_ = SensorNodeFault::kNone;
  std::uint64_t rejected_commands_ = 0;
};

}  // namespace activedoor::sim::ecus
