#include "activedoor/devices/ultrasonic.h"

#include <algorithm>

#include "activedoor/can/door_codec.h"
#include "codec_binding.h"

namespace activedoor::devices {
namespace {

namespace door = can::door;
using WireStatus = door::UltrasonicDistance::Status;

constexpr const char* kStatusLabels[] = {"Ok", "Blind", "Degraded", "Fault"};
constexpr double kMaxEcho = 4.094;  // [m] largest distance that is an echo (raw 4094)

// UltrasonicStatus is the VAL_ table of Ultrasonic_Status in hal/door.dbc, value for value.
static_assert(static_cast<int>(WireStatus::kOk) == static_cast<int>(UltrasonicStatus::kOk) &&
              static_cast<int>(WireStatus::kBlind) == static_cast<int>(UltrasonicStatus::kBlind) &&
              static_cast<int>(WireStatus::kDegraded) ==
                  static_cast<int>(UltrasonicStatus::kDegraded) &&
              static_cast<int>(WireStatus::kFault) == static_cast<int>(UltrasonicStatus::kFault));

}  // namespace

const char* ToString(UltrasonicStatus status) {
  const auto i = static_cast<std::size_t>(status);
  return i < std::size(kStatusLabels) ? kStatusLabels[i] : "?";
}

can::Expected<UltrasonicCodec> UltrasonicCodec::Create(const can::Database& db) {
  auto message = detail::BindProtectedMessage(db, door::UltrasonicDistance::layout());
  if (!message) return can::Error{message.message()};
  return UltrasonicCodec(**message, *(*message)->e2e_data_id);
}

can::Expected<can::Frame> UltrasonicCodec::Encode(const UltrasonicDistances& d) {
  auto wire = [](const std::optional<double>& distance) {
    return distance ? std::clamp(*distance, 0.0, kMaxEcho) : kUltrasonicNoEcho;
  };
  door::UltrasonicDistance out;
  out.status = static_cast<WireStatus>(d.status);
  out.distance1 = wire(d.distance[0]);
  out.distance2 = wire(d.distance[1]);
  out.distance3 = wire(d.distance[2]);
  out.distance4 = wire(d.distance[3]);
  return detail::PackProtected(*message_, out, protector_);
}

can::Status UltrasonicCodec::Decode(const can::Frame& frame, UltrasonicDistances& out) {
  // Unpack rejects raw values outside the value table, so the cast is in range.
  door::UltrasonicDistance in;
  if (auto s = detail::UnpackChecked(*message_, frame, in); !s) return s;
  auto echo = [](double d) {
    return d > kMaxEcho + 0.0005 ? std::nullopt : std::optional<double>(d);
  };
  out.status = static_cast<UltrasonicStatus>(in.status);
  out.distance = {echo(in.distance1), echo(in.distance2), echo(in.distance3), echo(in.distance4)};
  return {};
}

}  // namespace activedoor::devices
