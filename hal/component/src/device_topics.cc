#include "activedoor/hal/device_topics.h"

#include <numbers>

namespace activedoor::hal {
namespace {

constexpr double kRpmToRadPerS = 2.0 * std::numbers::pi / 60.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

msg::UltrasonicArrayStatus ToArrayStatus(devices::UltrasonicStatus status) {
  switch (status) {
    case devices::UltrasonicStatus::kOk:
      return msg::ULTRASONIC_OK;
    case devices::UltrasonicStatus::kBlind:
      return msg::ULTRASONIC_BLIND;
    case devices::UltrasonicStatus::kDegraded:
      return msg::ULTRASONIC_DEGRADED;
    case devices::UltrasonicStatus::kFault:
      return msg::ULTRASONIC_FAULT;
  }
  return msg::ULTRASONIC_FAULT;
}

}  // namespace

msg::LatchState ToLatchState(devices::LatchPosition latch) {
  switch (latch) {
    case devices::LatchPosition::kOpen:
      return msg::LATCH_OPEN;
    case devices::LatchPosition::kPreLatch:
    case devices::LatchPosition::kCinching:  // held in the first stage while being pulled in
      return msg::LATCH_PRE_LATCH;
    case devices::LatchPosition::kMainLatch:
      return msg::LATCH_MAIN_LATCH;
    case devices::LatchPosition::kReleasing:
      return msg::LATCH_RELEASING;
    case devices::LatchPosition::kFault:
      return msg::LATCH_FAULT;
  }
  return msg::LATCH_FAULT;
}

devices::LockRequestCode ToLockRequest(msg::LockRequest request) {
  switch (request) {
    case msg::LOCK_REQUEST_RELEASE:
      return devices::LockRequestCode::kRelease;
    case msg::LOCK_REQUEST_CINCH:
      return devices::LockRequestCode::kCinch;
    case msg::LOCK_REQUEST_NONE:
      return devices::LockRequestCode::kNone;
  }
  return devices::LockRequestCode::kNone;
}

void FillSensorFrame(const SensorValues& v, msg::SensorFrame& out) {
  std::uint32_t mask = 0;
  const auto bit = [](msg::SensorSignal signal) { return 1u << static_cast<unsigned>(signal); };
  if (v.fast_usable && v.fast.angle_valid) mask |= bit(msg::SENSOR_POTENTIOMETER);
  if (v.fast_usable && v.fast.accel_valid) mask |= bit(msg::SENSOR_ACCELEROMETER);
  if (v.fast_usable) mask |= bit(msg::SENSOR_TOUCH);
  if (v.slow_usable && v.slow.inclination_valid) mask |= bit(msg::SENSOR_INCLINATION);
  if (v.lock_usable) mask |= bit(msg::SENSOR_LATCH) | bit(msg::SENSOR_HANDLE);
  if (v.drives_usable) {
    mask |= bit(msg::SENSOR_ENCODER) | bit(msg::SENSOR_MOTOR_CURRENT) |
            bit(msg::SENSOR_MOTOR_SPEED) | bit(msg::SENSOR_ACTUATOR_FORCE);
  }
  const std::size_t n = v.drives.size();
  std::vector<std::int32_t> counts(n);
  std::vector<double> current(n), speed(n), force(n);
  for (std::size_t i = 0; i < n; ++i) {
    counts[i] = v.drives[i].encoder_count;
    current[i] = v.drives[i].motor_current;
    speed[i] = v.drives[i].motor_speed * kRpmToRadPerS;
    force[i] = v.drives[i].actuator_force;
  }
  out.joint_angle({v.fast.hinge_angle});
  out.encoder_count(counts);
  out.acceleration({v.fast.accel});
  out.inclination({v.slow.pitch * kDegToRad, v.slow.roll * kDegToRad});
  out.motor_current(current);
  out.motor_speed(speed);
  out.actuator_force(force);
  out.touch(v.fast.touch);
  out.handle_pulled(v.lock_usable && (v.lock.outer_handle || v.lock.inner_handle));
  out.latch_state(v.lock_usable ? ToLatchState(v.lock.latch) : msg::LATCH_UNKNOWN);
  out.valid_mask(mask);
}

void FillActuatorStatus(const gate::ActuatorGate::Output& gated,
                        const std::vector<devices::DriveFeedback>& drives,
                        std::uint32_t gate_rejections, std::uint32_t drive_fault_code,
                        msg::ActuatorStatus& out) {
  const std::size_t n = drives.size();
  std::vector<double> current(n), speed(n), temperature(n);
  for (std::size_t i = 0; i < n; ++i) {
    current[i] = drives[i].motor_current;
    speed[i] = drives[i].motor_speed * kRpmToRadPerS;
    temperature[i] = drives[i].temperature;
  }
  out.state(gated.state);
  out.gate_decision(gate::ToDecision(gated.drives.reason));
  out.applied_torque(std::vector<double>(gated.drives.torque.begin(),
                                         gated.drives.torque.begin() + static_cast<long>(n)));
  out.measured_current(current);
  out.motor_speed(speed);
  out.temperature(temperature);
  out.gate_rejections(gate_rejections);
  out.drive_fault_code(drive_fault_code);
}

void FillRanges(const devices::UltrasonicDistances* d, msg::UltrasonicRanges& out) {
  out.valid(d != nullptr);
  std::vector<msg::UltrasonicEcho> echoes;
  if (d != nullptr) {
    out.status(ToArrayStatus(d->status));
    for (const auto& distance : d->distance) {
      msg::UltrasonicEcho e;
      e.in_range(distance.has_value());
      e.distance(distance.value_or(0.0));
      echoes.push_back(e);
    }
  }
  out.echoes(std::move(echoes));
}

}  // namespace activedoor::hal
