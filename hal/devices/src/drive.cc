#include "activedoor/devices/drive.h"

#include <cmath>
#include <string>

#include "signal_lookup.h"

namespace activedoor::devices {
namespace {

constexpr double kTorqueMode = 3.0;  // VAL_ DriveNCmd_Mode 3 "Torque"

can::Status CheckJoint(int joint) {
  if (joint == 1 || joint == 2) return {};
  return can::Error{"drive joint must be 1 or 2, got " + std::to_string(joint)};
}

std::string Prefix(int joint, const char* kind) {
  return "Drive" + std::to_string(joint) + kind + "_";
}

// Resolves `names` into `indices` (same order); the first missing one is the error.
template <std::size_t N>
can::Status Resolve(const can::Message& message, const std::string& prefix,
                    const char* const (&names)[N], std::size_t* const (&indices)[N]) {
  for (std::size_t i = 0; i < N; ++i) {
    auto index = detail::FindSignal(message, prefix + names[i]);
    if (!index) return can::Error{index.message()};
    *indices[i] = *index;
  }
  return {};
}

can::Expected<std::uint16_t> DataId(const can::Message& message) {
  if (!message.e2e_data_id) {
    return can::Error{can::Where(message) + ": message " + message.name +
                      " is not E2E-protected (no E2EDataId)"};
  }
  if (auto layout = can::ValidateE2eLayout(message); !layout) return can::Error{layout.message()};
  return *message.e2e_data_id;
}

constexpr const char* kCommandSignals[] = {"Enable", "BrakeRelease", "FaultReset", "Mode",
                                           "TorqueSetpoint"};
constexpr const char* kFeedbackSignals[] = {
    "Enabled",      "BrakeReleased", "Fault",      "Ready",       "EncoderCount",
    "MotorCurrent", "ActuatorForce", "MotorSpeed", "Temperature", "FaultCode"};

}  // namespace

can::Expected<DriveCommandEncoder> DriveCommandEncoder::Create(const can::Database& db, int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message = detail::FindMessage(db, "Drive" + std::to_string(joint) + "_Command");
  if (!message) return can::Error{message.message()};
  auto data_id = DataId(**message);
  if (!data_id) return can::Error{data_id.message()};
  DriveCommandEncoder e(**message, *data_id);
  auto s = Resolve(**message, Prefix(joint, "Cmd"), kCommandSignals,
                   {&e.enable_, &e.brake_release_, &e.fault_reset_, &e.mode_, &e.torque_});
  if (!s) return can::Error{s.message()};
  e.values_.assign((*message)->signals.size(), 0.0);
  return e;
}

can::Expected<can::Frame> DriveCommandEncoder::Encode(const DriveCommand& command) {
  values_[enable_] = command.enable ? 1.0 : 0.0;
  values_[brake_release_] = command.brake_release ? 1.0 : 0.0;
  values_[fault_reset_] = command.fault_reset ? 1.0 : 0.0;
  values_[mode_] = kTorqueMode;
  values_[torque_] = command.torque;
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Expected<DriveCommandDecoder> DriveCommandDecoder::Create(const can::Database& db, int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message = detail::FindMessage(db, "Drive" + std::to_string(joint) + "_Command");
  if (!message) return can::Error{message.message()};
  DriveCommandDecoder d(**message);
  auto s = Resolve(**message, Prefix(joint, "Cmd"), kCommandSignals,
                   {&d.enable_, &d.brake_release_, &d.fault_reset_, &d.mode_, &d.torque_});
  if (!s) return can::Error{s.message()};
  return d;
}

can::Status DriveCommandDecoder::Decode(const can::Frame& frame, DriveCommand& out) {
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  if (v[mode_] != kTorqueMode || !decoded_.present[torque_]) {
    return can::Error{can::Where(*message_) + ": " + message_->name + " with mode " +
                      std::to_string(static_cast<int>(v[mode_])) + ", expected torque (3)"};
  }
  out.enable = v[enable_] != 0.0;
  out.brake_release = v[brake_release_] != 0.0;
  out.fault_reset = v[fault_reset_] != 0.0;
  out.torque = v[torque_];
  return {};
}

can::Expected<DriveFeedbackDecoder> DriveFeedbackDecoder::Create(const can::Database& db,
                                                                 int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message = detail::FindMessage(db, "Drive" + std::to_string(joint) + "_Feedback");
  if (!message) return can::Error{message.message()};
  DriveFeedbackDecoder d(**message);
  auto s = Resolve(**message, Prefix(joint, "Fb"), kFeedbackSignals,
                   {&d.enabled_, &d.brake_released_, &d.fault_, &d.ready_, &d.encoder_, &d.current_,
                    &d.force_, &d.speed_, &d.temperature_, &d.fault_code_});
  if (!s) return can::Error{s.message()};
  return d;
}

can::Status DriveFeedbackDecoder::Decode(const can::Frame& frame, DriveFeedback& out) {
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.enabled = v[enabled_] != 0.0;
  out.brake_released = v[brake_released_] != 0.0;
  out.fault = v[fault_] != 0.0;
  out.ready = v[ready_] != 0.0;
  out.encoder_count = static_cast<std::int32_t>(v[encoder_]);
  out.motor_current = v[current_];
  out.actuator_force = v[force_];
  out.motor_speed = v[speed_];
  out.temperature = v[temperature_];
  out.fault_code = static_cast<std::uint32_t>(v[fault_code_]);
  return {};
}

can::Expected<DriveFeedbackEncoder> DriveFeedbackEncoder::Create(const can::Database& db,
                                                                 int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message = detail::FindMessage(db, "Drive" + std::to_string(joint) + "_Feedback");
  if (!message) return can::Error{message.message()};
  auto data_id = DataId(**message);
  if (!data_id) return can::Error{data_id.message()};
  DriveFeedbackEncoder e(**message, *data_id);
  auto s = Resolve(**message, Prefix(joint, "Fb"), kFeedbackSignals,
                   {&e.enabled_, &e.brake_released_, &e.fault_, &e.ready_, &e.encoder_, &e.current_,
                    &e.force_, &e.speed_, &e.temperature_, &e.fault_code_});
  if (!s) return can::Error{s.message()};
  e.values_.assign((*message)->signals.size(), 0.0);
  return e;
}

can::Expected<can::Frame> DriveFeedbackEncoder::Encode(const DriveFeedback& feedback) {
  values_[enabled_] = feedback.enabled ? 1.0 : 0.0;
  values_[brake_released_] = feedback.brake_released ? 1.0 : 0.0;
  values_[fault_] = feedback.fault ? 1.0 : 0.0;
  values_[ready_] = feedback.ready ? 1.0 : 0.0;
  values_[encoder_] = feedback.encoder_count;
  values_[current_] = feedback.motor_current;
  values_[force_] = feedback.actuator_force;
  values_[speed_] = feedback.motor_speed;
  values_[temperature_] = feedback.temperature;
  values_[fault_code_] = feedback.fault_code;
  return detail::EncodeProtected(*message_, values_, protector_);
}

}  // namespace activedoor::devices
