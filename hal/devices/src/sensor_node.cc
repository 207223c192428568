#include "activedoor/devices/sensor_node.h"

#include "activedoor/can/door_codec.h"
#include "codec_binding.h"

namespace activedoor::devices {

namespace door = can::door;

can::Expected<SensorNodeFastCodec> SensorNodeFastCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::DoorSensorFast::layout());
  if (!message) return can::Error{message.message()};
  return SensorNodeFastCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> SensorNodeFastCodec::Encode(const SensorNodeFast& value) {
  door::DoorSensorFast out;
  out.touch = value.touch;
  out.angle_valid = value.angle_valid;
  out.accel_valid = value.accel_valid;
  out.hinge_angle = value.hinge_angle;
  out.accel = value.accel;
  out.sample_age = value.sample_age;
  return detail::PackProtected(*message_, out, protector_);
}

can::Status SensorNodeFastCodec::Decode(const can::Frame& frame, SensorNodeFast& out) {
  door::DoorSensorFast in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  out.touch = in.touch;
  out.angle_valid = in.angle_valid;
  out.accel_valid = in.accel_valid;
  out.hinge_angle = in.hinge_angle;
  out.accel = in.accel;
  out.sample_age = in.sample_age;
  return {};
}

can::Expected<SensorNodeSlowCodec> SensorNodeSlowCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::DoorSensorSlow::layout());
  if (!message) return can::Error{message.message()};
  return SensorNodeSlowCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> SensorNodeSlowCodec::Encode(const SensorNodeSlow& value) {
  using Slow = door::DoorSensorSlow;
  Slow out;
  out.inclination_valid = value.inclination_valid;
  for (can::Status s : {detail::ToMember(*message_, Slow::kPitchSignal, value.pitch, out.pitch),
                        detail::ToMember(*message_, Slow::kRollSignal, value.roll, out.roll),
                        detail::ToMember(*message_, Slow::kTemperatureSignal, value.temperature,
                                         out.temperature)}) {
    if (!s) return can::Error{s.message()};
  }
  return detail::PackProtected(*message_, out, protector_);
}

can::Status SensorNodeSlowCodec::Decode(const can::Frame& frame, SensorNodeSlow& out) {
  door::DoorSensorSlow in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  out.inclination_valid = in.inclination_valid;
  out.pitch = in.pitch;
  out.roll = in.roll;
  out.temperature = in.temperature;
  return {};
}

}  // namespace activedoor::devices
