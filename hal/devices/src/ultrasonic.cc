#include "activedoor/devices/ultrasonic.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "signal_lookup.h"

namespace activedoor::devices {
namespace {

constexpr const char* kStatusLabels[] = {"Ok", "Blind", "Degraded", "Fault"};
constexpr double kMaxEcho = 4.094;  // [m] largest distance that is an echo (raw 4094)

}  // namespace

const char* ToString(UltrasonicStatus status) {
  const auto i = static_cast<std::size_t>(status);
  return i < std::size(kStatusLabels) ? kStatusLabels[i] : "?";
}

can::Expected<UltrasonicCodec> UltrasonicCodec::Create(const can::Database& db) {
  auto message = detail::FindProtectedMessage(db, "Ultrasonic_Distance");
  if (!message) return can::Error{message.message()};
  UltrasonicCodec c(**message, *(*message)->e2e_data_id);
  auto s = detail::ResolveSignals(**message, {{"Ultrasonic_Status", &c.status_},
                                              {"Ultrasonic_Distance1", &c.distance_[0]},
                                              {"Ultrasonic_Distance2", &c.distance_[1]},
                                              {"Ultrasonic_Distance3", &c.distance_[2]},
                                              {"Ultrasonic_Distance4", &c.distance_[3]}});
  if (!s) return can::Error{s.message()};
  if (auto t = detail::CheckValueTable(**message, c.status_, kStatusLabels); !t) {
    return can::Error{t.message()};
  }
  c.values_.assign((*message)->signals.size(), 0.0);
  return c;
}

can::Expected<can::Frame> UltrasonicCodec::Encode(const UltrasonicDistances& d) {
  values_[status_] = static_cast<double>(d.status);
  for (std::size_t i = 0; i < kUltrasonicChannels; ++i) {
    values_[distance_[i]] =
        d.distance[i] ? std::clamp(*d.distance[i], 0.0, kMaxEcho) : kUltrasonicNoEcho;
  }
  return detail::EncodeProtected(*message_, values_, protector_);
}

can::Status UltrasonicCodec::Decode(const can::Frame& frame, UltrasonicDistances& out) {
  // can::Decode rejects raw values outside the value table, so the cast is in range.
  if (auto s = can::Decode(*message_, frame, decoded_); !s) return s;
  const auto& v = decoded_.values;
  out.status = static_cast<UltrasonicStatus>(std::lround(v[status_]));
  for (std::size_t i = 0; i < kUltrasonicChannels; ++i) {
    const double d = v[distance_[i]];
    out.distance[i] = d > kMaxEcho + 0.0005 ? std::nullopt : std::optional<double>(d);
  }
  return {};
}

}  // namespace activedoor::devices
