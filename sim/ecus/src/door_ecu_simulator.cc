#include "activedoor/sim/ecus/door_ecu_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace activedoor::sim::ecus {
namespace {

constexpr double kRadPerSToRpm = 60.0 / (2.0 * std::numbers::pi);
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kCountsPerRev = 480.0;
// Signal ranges of hal/door.dbc; values are clamped to them before encoding.
constexpr double kMaxCurrent = 32.0;                // Drive1Fb_MotorCurrent [A]
constexpr double kMaxSpeed = 20000.0;               // Drive1Fb_MotorSpeed [rpm]
constexpr double kMaxForce = 3000.0;                // Drive1Fb_ActuatorForce [N]
constexpr std::int64_t kMinEventGapNs = 5'000'000;  // event-triggered frames, at most every 5 ms
constexpr double kMinAngle = -0.5;                  // DoorSensorFast_HingeAngle [rad]
constexpr double kMaxAngle = 2.5;
constexpr double kMaxAccel = 16.0;        // DoorSensorFast_Accel [m/s^2]
constexpr double kMaxInclination = 90.0;  // DoorSensorSlow_Pitch/Roll [deg]

// The sensor node's frame as the fault makes it: dropped (false) or with a broken CRC.
bool ApplySensorNodeFault(SensorNodeFault fault, can::Frame& frame) {
  if (fault == SensorNodeFault::kSilent) return false;
  if (fault == SensorNodeFault::kBadCrc) frame.data[0] ^= 0xFF;
  return true;
}

}  // namespace

const char* ToString(SensorNodeFault fault) {
  switch (fault) {
    case SensorNodeFault::kNone:
      return "none";
    case SensorNodeFault::kSilent:
      return "silent";
    case SensorNodeFault::kBadCrc:
      return "bad_crc";
  }
  return "?";
}

std::optional<SensorNodeFault> ParseSensorNodeFault(std::string_view text) {
  for (auto f : {SensorNodeFault::kNone, SensorNodeFault::kSilent, SensorNodeFault::kBadCrc}) {
    if (text == ToString(f)) return f;
  }
  return std::nullopt;
}

// The drive seen by the plant: an ideal torque source (command: torque [N m]) and, while engaged,
// the holding brake as a dry friction level.
class DoorEcuSimulator::Drive final : public DoorActuator {
 public:
  explicit Drive(double brake_holding_torque) : brake_holding_torque_(brake_holding_torque) {}
  void SetCommand(double torque) override { torque_ = torque; }
  void SetBrake(bool engaged) { brake_engaged_ = engaged; }
  ActuatorEffect Effect(const DoorMotion& /*motion*/) const override {
    return {.torque = torque_,
            .dry_friction = brake_engaged_ ? brake_holding_torque_ : 0.0,
            .damping = 0.0};
  }
  void Advance(double /*dt*/, const DoorMotion& /*motion*/) override {}

 private:
  double brake_holding_torque_;
  double torque_ = 0.0;
  bool brake_engaged_ = true;
};

runtime::Expected<DoorEcuSimulator> DoorEcuSimulator::Create(can::Database db,
                                                             const DoorEcuConfig& config) {
  auto database = std::make_unique<can::Database>(std::move(db));
  auto decoder = devices::DriveCommandDecoder::Create(*database, 1);
  if (!decoder) return runtime::Error{decoder.message()};
  auto receiver = devices::ProtectedReceiver::Create(decoder->message());
  if (!receiver) return runtime::Error{receiver.message()};
  auto feedback = devices::DriveFeedbackEncoder::Create(*database, 1);
  if (!feedback) return runtime::Error{feedback.message()};
  auto fast = devices::SensorNodeFastCodec::Create(*database);
  if (!fast) return runtime::Error{fast.message()};
  auto slow = devices::SensorNodeSlowCodec::Create(*database);
  if (!slow) return runtime::Error{slow.message()};

  auto lock_status = devices::DoorLockStatusCodec::Create(*database);
  if (!lock_status) return runtime::Error{lock_status.message()};
  auto lock_command = devices::DoorLockCommandCodec::Create(*database);
  if (!lock_command) return runtime::Error{lock_command.message()};
  auto lock_rx = devices::ProtectedReceiver::Create(lock_command->message());
  if (!lock_rx) return runtime::Error{lock_rx.message()};
  auto buttons = devices::RemoteButtonsCodec::Create(*database);
  if (!buttons) return runtime::Error{buttons.message()};
  auto ultrasonic = devices::UltrasonicCodec::Create(*database);
  if (!ultrasonic) return runtime::Error{ultrasonic.message()};
  if (auto s = config.lock.Validate(); !s) return runtime::Error{s.message()};
  auto spindle = SpindleKinematics::Create(config.spindle_la, config.spindle_lc, config.spindle_lm);
  if (!spindle) return runtime::Error{"spindle geometry: " + spindle.message()};

  auto drive = std::make_unique<Drive>(config.brake_holding_torque);
  Drive* drive_ptr = drive.get();
  auto plant = SwingDoorPlant::Create(config.door, std::move(drive));
  if (!plant) return runtime::Error{plant.message()};
  plant->SetVehicleInclination(config.inclination);
  plant->Reset(
      {.angle = config.initial_angle, .velocity = 0.0, .latched = config.initially_latched});
  return DoorEcuSimulator(std::move(database), config, std::move(*plant), drive_ptr,
                          std::move(*decoder), *receiver, std::move(*feedback), std::move(*fast),
                          std::move(*slow),
                          Peripherals{std::move(*lock_status), std::move(*lock_command), *lock_rx,
                                      std::move(*buttons), std::move(*ultrasonic)},
                          *spindle);
}

DoorEcuSimulator::DoorEcuSimulator(
    std::unique_ptr<can::Database> database, const DoorEcuConfig& config, SwingDoorPlant plant,
    Drive* drive, devices::DriveCommandDecoder decoder, devices::ProtectedReceiver receiver,
    devices::DriveFeedbackEncoder feedback, devices::SensorNodeFastCodec fast,
    devices::SensorNodeSlowCodec slow, Peripherals peripherals, SpindleKinematics spindle)
    : database_(std::move(database)),
      config_(config),
      plant_(std::move(plant)),
      drive_model_(drive),
      sensors_(config.sensors, config.seed),
      decoder_(std::move(decoder)),
      receiver_(receiver),
      feedback_(std::move(feedback)),
      fast_(std::move(fast)),
      slow_(std::move(slow)),
      peripherals_(std::move(peripherals)),
      spindle_(spindle),
      lock_(config.lock, plant_.state().latched) {}

void DoorEcuSimulator::SetButtons(const devices::RemoteButtons& buttons) { buttons_ = buttons; }

void DoorEcuSimulator::ReceiveLockCommand(std::int64_t now_ns, const can::Frame& frame) {
  const can::E2eResult result = peripherals_.lock_rx.Check(frame, now_ns);
  devices::LockRequestCode request = devices::LockRequestCode::kNone;
  if (!result.released || !peripherals_.lock_command.Decode(frame, request)) {
    ++rejected_lock_commands_;
    return;
  }
  lock_request_ = request;
  lock_request_ns_ = now_ns;
}

void DoorEcuSimulator::Receive(std::int64_t now_ns, std::span<const can::Frame> received) {
  const can::Message& m = receiver_.message();
  const can::Message& lock = peripherals_.lock_command.message();
  for (const can::Frame& frame : received) {
    if (frame.id == lock.id && frame.extended == lock.extended) {
      ReceiveLockCommand(now_ns, frame);
      continue;
    }
    if (frame.id != m.id || frame.extended != m.extended) continue;
    const can::E2eResult result = receiver_.Check(frame, now_ns);
    devices::DriveCommand command;
    if (!result.released || !decoder_.Decode(frame, command)) {
      ++rejected_commands_;
      continue;
    }
    command_ = command;
    command_ns_ = now_ns;
  }
  (void)receiver_.Poll(now_ns);
  (void)peripherals_.lock_rx.Poll(now_ns);
}

runtime::Expected<std::vector<can::Frame>> DoorEcuSimulator::Step(
    std::int64_t now_ns, std::span<const can::Frame> received) {
  Receive(now_ns, received);

  const bool fresh = command_ns_ && now_ns - *command_ns_ < config_.command_timeout_ns;
  drive_ = {};
  if (fresh && command_->enable) {
    drive_.enabled = true;
    drive_.torque = std::clamp(command_->torque, -config_.max_torque, config_.max_torque);
  }
  drive_.brake_released = fresh && command_->brake_release;
  if (!config_.drive_fitted) drive_ = {};  // a passive door: nothing drives, nothing brakes
  drive_model_->SetBrake(config_.drive_fitted && !drive_.brake_released);

  const double dt = static_cast<double>(config_.step_ns) * 1e-9;
  const double closing_speed = -plant_.state().velocity;  // before the step: see DoorLockModel
  plant_.Step(dt, {.user_torque = user_.torque, .actuator_command = drive_.torque},  // [N m]
              contacts_);

  // A lock request holds while its 20 ms command keeps coming (the receiver's timeout).
  const bool request_fresh =
      lock_request_ns_ &&
      now_ns - *lock_request_ns_ <= peripherals_.lock_rx.checker().config().timeout_ns;
  const auto effect =
      lock_.Step(now_ns, request_fresh ? lock_request_ : devices::LockRequestCode::kNone,
                 plant_.state().latched, closing_speed);
  if (effect.unlatch) plant_.Unlatch();
  const SwingDoorReadings readings = sensors_.Sample(dt, plant_, user_.contact_force);

  std::vector<can::Frame> out;
  if (auto s = Send(now_ns, readings, out); !s) return runtime::Error{s.message()};
  return out;
}

runtime::Status DoorEcuSimulator::Send(std::int64_t now_ns, const SwingDoorReadings& r,
                                       std::vector<can::Frame>& out) {
  devices::SensorNodeFast fast{.touch = r.touch,
                               .angle_valid = true,
                               .accel_valid = true,
                               .hinge_angle = std::clamp(r.potentiometer, kMinAngle, kMaxAngle),
                               .accel = std::clamp(r.acceleration, -kMaxAccel, kMaxAccel),
                               .sample_age = 0.0};
  auto fast_frame = fast_.Encode(fast);
  if (!fast_frame) return fast_frame.status();
  if (ApplySensorNodeFault(sensor_fault_, *fast_frame)) out.push_back(*fast_frame);

  const SwingDoorState& state = plant_.state();
  const double motor_angle = config_.gear_ratio * state.angle;
  const double counts = std::floor(motor_angle / (2.0 * std::numbers::pi / kCountsPerRev));
  devices::DriveFeedback fb{
      .enabled = drive_.enabled,
      .brake_released = drive_.brake_released,
      .fault = false,
      .ready = true,
      .encoder_count = static_cast<std::int32_t>(std::clamp(counts, -2.0e9, 2.0e9)),
      .motor_current =
          std::clamp(drive_.torque / config_.torque_per_amp, -kMaxCurrent, kMaxCurrent),
      .actuator_force =
          std::clamp(drive_.torque * spindle_.Jacobian(state.angle), -kMaxForce, kMaxForce),
      .motor_speed =
          std::clamp(config_.gear_ratio * state.velocity * kRadPerSToRpm, -kMaxSpeed, kMaxSpeed),
      .temperature = config_.temperature,
      .fault_code = 0};
  auto fb_frame = feedback_.Encode(fb);
  if (!fb_frame) return fb_frame.status();
  if (config_.drive_fitted) out.push_back(*fb_frame);

  if (!last_slow_ns_ || now_ns - *last_slow_ns_ >= config_.slow_period_ns) {
    last_slow_ns_ = now_ns;
    devices::SensorNodeSlow slow{
        .inclination_valid = true,
        .pitch = std::clamp(r.inclination.pitch * kRadToDeg, -kMaxInclination, kMaxInclination),
        .roll = std::clamp(r.inclination.roll * kRadToDeg, -kMaxInclination, kMaxInclination),
        .temperature = config_.temperature};
    auto slow_frame = slow_.Encode(slow);
    if (!slow_frame) return slow_frame.status();
    if (ApplySensorNodeFault(sensor_fault_, *slow_frame)) out.push_back(*slow_frame);
  }
  return SendPeripherals(now_ns, out);
}

runtime::Status DoorEcuSimulator::SendPeripherals(std::int64_t now_ns,
                                                  std::vector<can::Frame>& out) {
  const devices::DoorLockStatus status{.latch = lock_.latch(),
                                       .locked = lock_.locked(),
                                       .outer_handle = false,
                                       .inner_handle = false,
                                       .ajar = lock_.latch() == devices::LatchPosition::kOpen};
  // Cyclic, and at once on a change but at most every kMinEventGapNs (doc/can-bus-load.md).
  const auto due = [now_ns](const std::optional<std::int64_t>& last, std::int64_t period,
                            bool changed) {
    if (!last) return true;
    const std::int64_t since = now_ns - *last;
    return since >= period || (changed && since >= kMinEventGapNs);
  };
  if (due(last_lock_status_ns_, config_.lock_status_period_ns,
          last_lock_status_ && status != *last_lock_status_)) {
    auto frame = peripherals_.lock_status.Encode(status);
    if (!frame) return frame.status();
    out.push_back(*frame);
    last_lock_status_ns_ = now_ns;
    last_lock_status_ = status;
  }
  if (buttons_ && due(last_buttons_ns_, config_.buttons_period_ns,
                      last_buttons_sent_ && *buttons_ != *last_buttons_sent_)) {
    auto frame = peripherals_.buttons.Encode(*buttons_);
    if (!frame) return frame.status();
    out.push_back(*frame);
    last_buttons_ns_ = now_ns;
    last_buttons_sent_ = buttons_;
  }
  if (ultrasonic_ && due(last_ultrasonic_ns_, config_.ultrasonic_period_ns, false)) {
    auto frame = peripherals_.ultrasonic.Encode(*ultrasonic_);
    if (!frame) return frame.status();
    out.push_back(*frame);
    last_ultrasonic_ns_ = now_ns;
  }
  return {};
}

}  // namespace activedoor::sim::ecus
