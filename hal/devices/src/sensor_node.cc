#include "activedoor/devices/sensor_node.h"

#include <string>

#include "signal_lookup.h"

namespace activedoor::devices {
namespace {

can::Status Resolve(const can::Message& message, const char* prefix,
                    std::initializer_list<std::pair<const char*, std::size_t*>> signals) {
  for (const auto& [name, index] : signals) {
    auto found = detail::FindSignal(message, std::string(prefix) + name);
    if (!found) return can::Error{found.message()};
    *index = *found;
  }
  return {};
}

}  // namespace

can::Expected<SensorNodeFastCodec> SensorNodeFastCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "DoorSensor_Fast");
  if (!message) return can::Error{message.message()};
  SensorNodeFastCodec c(**message, *(*message)->e2e_data_id);
  auto s = Resolve(**message, "DoorSensorFast_",
                   {{"Touch", &c.touch_},
                    {"AngleValid", &c.angle_valid_},
                    {"AccelValid", &c.accel_valid_},
                    {"HingeAngle", &c.angle_},
                    {"Accel", &c.accel_},
                    {"SampleAge", &c.age_}});
  if (!s) return can::Error{s.message()};
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> SensorNodeFastCodec::Encode(const SensorNodeFast& value) {
  values_[touch_] = value.touch ? 1.0 : 0.0;
  values_[angle_valid_] = value.angle_valid ? 1.0 : 0.0;
  values_[accel_valid_] = value.accel_valid ? 1.0 : 0.0;
  values_[angle_] = value.hinge_angle;
  values_[accel_] = value.accel;
  values_[age_] = value.sample_age;
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status SensorNodeFastCodec::Decode(const can::Frame& frame, SensorNodeFast& out) {
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.touch = v[touch_] != 0.0;
  out.angle_valid = v[angle_valid_] != 0.0;
  out.accel_valid = v[accel_valid_] != 0.0;
  out.hinge_angle = v[angle_];
  out.accel = v[accel_];
  out.sample_age = v[age_];
  return {};
}

can::Expected<SensorNodeSlowCodec> SensorNodeSlowCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "DoorSensor_Slow");
  if (!message) return can::Error{message.message()};
  SensorNodeSlowCodec c(**message, *(*message)->e2e_data_id);
  auto s = Resolve(**message, "DoorSensorSlow_",
                   {{"InclinationValid", &c.valid_},
                    {"Pitch", &c.pitch_},
                    {"Roll", &c.roll_},
                    {"Temperature", &c.temperature_}});
  if (!s) return can::Error{s.message()};
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> SensorNodeSlowCodec::Encode(const SensorNodeSlow& value) {
  values_[valid_] = value.inclination_valid ? 1.0 : 0.0;
  values_[pitch_] = value.pitch;
  values_[roll_] = value.roll;
  values_[temperature_] = value.temperature;
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status SensorNodeSlowCodec::Decode(const can::Frame& frame, SensorNodeSlow& out) {
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.inclination_valid = v[valid_] != 0.0;
  out.pitch = v[pitch_];
  out.roll = v[roll_];
  out.temperature = v[temperature_];
  return {};
}

}  // namespace activedoor::devices
