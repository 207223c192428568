// The simulated drive ECU (Drive1) and sensor node of a 1-DOF swing door, as plain C++ on
// simulated time: what a real door puts on its CAN bus, computed from the SwingDoorPlant.
//
// Every Step(now, received) (one per step_ns, 1 ms):
//   1. Drive1_Command frames among `received` are E2E-checked (ProtectedReceiver) and decoded;
//      the last released one holds. Once the last released command is command_timeout_ns old
//      (5 ms, the DBC's "safe torque off after 5 ms"; here at once, no ramp) the drive applies
//      zero torque, output stage off and holding brake engaged; a command with enable = 0
//      gives zero torque too, brake as commanded.
//   2. The plant advances by step_ns with the drive's torque tau_A at the hinge:
//        tau_A = enabled ? clamp(torque setpoint, +-max_torque) : 0
//      and, while the brake is engaged, a dry friction of brake_holding_torque that joins the
//      hinge's stick/slip (a door at rest stays at rest below it).
//   3. The sensors are sampled and DoorSensor_Fast + Drive1_Feedback are returned (every step),
//      DoorSensor_Slow every slow_period_ns; all E2E-protected (alive counter, CRC). A sensor
//      node fault (SetSensorNodeFault) drops or corrupts the two sensor-node frames.
// The drive is an ideal rotary torque source behind a gear of `gear_ratio`:
//   motor angle = gear_ratio phi, encoder = floor(motor angle / (2 pi / 480)),
//   motor speed = gear_ratio phi_dot, motor current = tau_A / torque_per_amp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/protected_receiver.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/runtime/result.h"
#include "activedoor/sim/sensors/swing_door_sensors.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/vehicle_inclination.h"

namespace activedoor::sim::ecus {

struct DoorEcuConfig {
  SwingDoorParams door;
  SwingDoorSensorParams sensors;
  VehicleInclination inclination;               // [rad]
  double initial_angle = 0.35;                  // [rad] door at rest there at start
  std::uint64_t seed = 1;                       // sensor noise
  std::int64_t step_ns = 1'000'000;             // plant step per Step()
  std::int64_t slow_period_ns = 100'000'000;    // DoorSensor_Slow period
  std::int64_t command_timeout_ns = 5'000'000;  // safe torque off without a valid command
  double max_torque = 150.0;                    // [N m] setpoint limit of the drive
  double brake_holding_torque = 40.0;           // [N m] dry friction of the engaged brake
  double gear_ratio = 100.0;                    // motor turns per hinge turn
  double torque_per_amp = 5.0;                  // [N m/A] at the hinge
  double temperature = 30.0;                    // [degC] reported by drive and sensor node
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
  // Silences or corrupts the sensor node from the next Step on (kNone: back to normal; the
  // alive counter ran on meanwhile, so the receiver sees a counter jump, as after a restart).
  void SetSensorNodeFault(SensorNodeFault fault) { sensor_fault_ = fault; }
  SensorNodeFault sensor_node_fault() const { return sensor_fault_; }

  const SwingDoorPlant& plant() const { return plant_; }
  const DriveOutput& drive() const { return drive_; }
  // The newest released command, if any (whether it still holds: drive()).
  const std::optional<devices::DriveCommand>& last_command() const { return command_; }
  // Frames of Drive1_Command that were received but not released (E2E) or not decodable.
  std::uint64_t rejected_commands() const { return rejected_commands_; }
  const can::Database& database() const { return *database_; }

 private:
  class Drive;
  DoorEcuSimulator(std::unique_ptr<can::Database> database, const DoorEcuConfig& config,
                   SwingDoorPlant plant, Drive* drive, devices::DriveCommandDecoder decoder,
                   devices::ProtectedReceiver receiver, devices::DriveFeedbackEncoder feedback,
                   devices::SensorNodeFastCodec fast, devices::SensorNodeSlowCodec slow);
  void Receive(std::int64_t now_ns, std::span<const can::Frame> received);
  runtime::Status Send(std::int64_t now_ns, const SwingDoorReadings& r,
                       std::vector<can::Frame>& out);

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
  std::optional<devices::DriveCommand> command_;
  std::optional<std::int64_t> command_ns_;
  std::optional<std::int64_t> last_slow_ns_;
  DriveOutput drive_;
  UserContact user_;
  SensorNodeFault sensor_fault_ = SensorNodeFault::kNone;
  std::uint64_t rejected_commands_ = 0;
};

}  // namespace activedoor::sim::ecus
