#include "activedoor/devices/drive.h"

#include <string>

#include "activedoor/can/door_codec.h"
#include "codec_binding.h"

namespace activedoor::devices {
namespace {

namespace door = can::door;

can::Status CheckJoint(int joint) {
  if (joint == 1 || joint == 2) return {};
  return can::Error{"drive joint must be 1 or 2, got " + std::to_string(joint)};
}

// Drive1_* and Drive2_* share one layout; the generated structs differ only in the name, so
// one template serves both joints.
template <class Command>
can::Expected<can::Frame> EncodeCommand(const can::Message& message, const DriveCommand& in,
                                        can::E2eProtector& protector) {
  Command out;
  out.enable = in.enable;
  out.brake_release = in.brake_release;
  out.fault_reset = in.fault_reset;
  out.mode = Command::Mode::kTorque;
  out.torque_setpoint = in.torque;
  return detail::PackProtected(message, out, protector);
}

template <class Command>
can::Status DecodeCommand(const can::Message& message, const can::Frame& frame, DriveCommand& out) {
  Command in;
  if (auto s = detail::UnpackChecked(message, frame, in); !s) return s;
  if (in.mode != Command::Mode::kTorque) {
    return can::Error{can::Where(message) + ": " + message.name + " with mode " +
                      std::to_string(static_cast<int>(in.mode)) + ", expected torque (3)"};
  }
  out.enable = in.enable;
  out.brake_release = in.brake_release;
  out.fault_reset = in.fault_reset;
  out.torque = in.torque_setpoint;
  return {};
}

template <class Feedback>
can::Status DecodeFeedback(const can::Message& message, const can::Frame& frame,
                           DriveFeedback& out) {
  Feedback in;
  if (auto s = detail::UnpackChecked(message, frame, in); !s) return s;
  out.enabled = in.enabled;
  out.brake_released = in.brake_released;
  out.fault = in.fault;
  out.ready = in.ready;
  out.encoder_count = in.encoder_count;
  out.motor_current = in.motor_current;
  out.actuator_force = in.actuator_force;
  out.motor_speed = in.motor_speed;
  out.temperature = in.temperature;
  out.fault_code = static_cast<std::uint32_t>(in.fault_code);
  return {};
}

template <class Feedback>
can::Expected<can::Frame> EncodeFeedback(const can::Message& message, const DriveFeedback& in,
                                         can::E2eProtector& protector) {
  Feedback out;
  out.enabled = in.enabled;
  out.brake_released = in.brake_released;
  out.fault = in.fault;
  out.ready = in.ready;
  out.encoder_count = in.encoder_count;
  out.motor_current = in.motor_current;
  out.actuator_force = in.actuator_force;
  std::underlying_type_t<typename Feedback::FaultCode> fault_code = 0;
  for (can::Status s :
       {detail::ToMember(message, Feedback::kMotorSpeedSignal, in.motor_speed, out.motor_speed),
        detail::ToMember(message, Feedback::kTemperatureSignal, in.temperature, out.temperature),
        detail::ToMember(message, Feedback::kFaultCodeSignal, static_cast<double>(in.fault_code),
                         fault_code)}) {
    if (!s) return can::Error{s.message()};
  }
  out.fault_code = static_cast<typename Feedback::FaultCode>(fault_code);
  return detail::PackProtected(message, out, protector);
}

template <class Joint1, class Joint2>
const can::MessageLayout& LayoutOf(int joint) {
  return joint == 1 ? Joint1::layout() : Joint2::layout();
}

}  // namespace

can::Expected<DriveCommandEncoder> DriveCommandEncoder::Create(const can::Database& db, int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message =
      detail::BindProtectedMessage(db, LayoutOf<door::Drive1Command, door::Drive2Command>(joint));
  if (!message) return can::Error{message.message()};
  return DriveCommandEncoder(**message, *(*message)->e2e_data_id, joint);
}

can::Expected<can::Frame> DriveCommandEncoder::Encode(const DriveCommand& command) {
  return joint_ == 1 ? EncodeCommand<door::Drive1Command>(*message_, command, protector_)
                     : EncodeCommand<door::Drive2Command>(*message_, command, protector_);
}

can::Expected<DriveCommandDecoder> DriveCommandDecoder::Create(const can::Database& db, int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message = detail::BindMessage(db, LayoutOf<door::Drive1Command, door::Drive2Command>(joint));
  if (!message) return can::Error{message.message()};
  return DriveCommandDecoder(**message, joint);
}

can::Status DriveCommandDecoder::Decode(const can::Frame& frame, DriveCommand& out) {
  return joint_ == 1 ? DecodeCommand<door::Drive1Command>(*message_, frame, out)
                     : DecodeCommand<door::Drive2Command>(*message_, frame, out);
}

can::Expected<DriveFeedbackDecoder> DriveFeedbackDecoder::Create(const can::Database& db,
                                                                 int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message =
      detail::BindMessage(db, LayoutOf<door::Drive1Feedback, door::Drive2Feedback>(joint));
  if (!message) return can::Error{message.message()};
  return DriveFeedbackDecoder(**message, joint);
}

can::Status DriveFeedbackDecoder::Decode(const can::Frame& frame, DriveFeedback& out) {
  return joint_ == 1 ? DecodeFeedback<door::Drive1Feedback>(*message_, frame, out)
                     : DecodeFeedback<door::Drive2Feedback>(*message_, frame, out);
}

can::Expected<DriveFeedbackEncoder> DriveFeedbackEncoder::Create(const can::Database& db,
                                                                 int joint) {
  if (auto s = CheckJoint(joint); !s) return can::Error{s.message()};
  auto message =
      detail::BindProtectedMessage(db, LayoutOf<door::Drive1Feedback, door::Drive2Feedback>(joint));
  if (!message) return can::Error{message.message()};
  return DriveFeedbackEncoder(**message, *(*message)->e2e_data_id, joint);
}

can::Expected<can::Frame> DriveFeedbackEncoder::Encode(const DriveFeedback& feedback) {
  return joint_ == 1 ? EncodeFeedback<door::Drive1Feedback>(*message_, feedback, protector_)
                     : EncodeFeedback<door::Drive2Feedback>(*message_, feedback, protector_);
}

}  // namespace activedoor::devices
