#include "activedoor/can/e2e_protector.h"

#include "activedoor/can/crc16.h"
#include "activedoor/can/crc8.h"

namespace activedoor::can {

const char* ToString(E2eProfile profile) {
  switch (profile) {
    case E2eProfile::kP01:
      return "P01";
    case E2eProfile::kP05:
      return "P05";
  }
  return "?";
}

std::uint8_t E2eHeaderSize(E2eProfile profile) { return profile == E2eProfile::kP05 ? 3 : 2; }

std::uint16_t E2eCounterModulo(E2eProfile profile) {
  return profile == E2eProfile::kP05 ? 256 : kE2eCounterModulo;
}

std::uint8_t E2eCrc(std::uint16_t data_id, std::span<const std::uint8_t> payload) {
  const std::uint8_t id[2] = {static_cast<std::uint8_t>(data_id & 0xFF),
                              static_cast<std::uint8_t>(data_id >> 8)};
  std::uint8_t crc = Crc8SaeJ1850Raw(id, 0x00);
  if (payload.size() > 1) crc = Crc8SaeJ1850Raw(payload.subspan(1), crc);
  return crc;
}

std::uint16_t E2eComputeCrc(E2eProfile profile, std::uint16_t data_id,
                            std::span<const std::uint8_t> payload) {
  if (profile == E2eProfile::kP01) return E2eCrc(data_id, payload);
  // P05: the data after the CRC field first, then the data ID, low byte first.
  const std::uint8_t id[2] = {static_cast<std::uint8_t>(data_id & 0xFF),
                              static_cast<std::uint8_t>(data_id >> 8)};
  std::uint16_t crc = 0xFFFF;
  if (payload.size() > 2) crc = Crc16CcittFalseRaw(payload.subspan(2), crc);
  return Crc16CcittFalseRaw(id, crc);
}

std::uint16_t E2eReadCrc(E2eProfile profile, std::span<const std::uint8_t> payload) {
  if (profile == E2eProfile::kP01) return payload[0];
  return static_cast<std::uint16_t>(payload[0] | (payload[1] << 8));
}

std::uint8_t E2eReadCounter(E2eProfile profile, std::span<const std::uint8_t> payload) {
  return profile == E2eProfile::kP05 ? payload[2] : E2eCounter(payload);
}

Expected<E2eProfile> E2eProfileOf(const Message& message) {
  const Attribute* attribute = message.FindAttribute("E2EProfile");
  if (attribute == nullptr) return E2eProfile::kP01;
  const std::string* label = std::get_if<std::string>(&attribute->value);
  if (label != nullptr && *label == "P01") return E2eProfile::kP01;
  if (label != nullptr && *label == "P05") return E2eProfile::kP05;
  return Error{message.name + " (" + Where(message) +
               "): attribute E2EProfile must be \"P01\" or \"P05\"" +
               (label ? ", is \"" + *label + "\"" : std::string())};
}

Status ValidateE2eLayout(const Message& message) {
  const std::string what = message.name + " (" + Where(message) + ")";
  if (!message.e2e_data_id) return Error{what + ": not E2E-protected (no E2EDataId attribute)"};
  Expected<E2eProfile> profile = E2eProfileOf(message);
  if (!profile) return Error{profile.message()};
  const bool p05 = *profile == E2eProfile::kP05;
  if (message.size < E2eHeaderSize(*profile)) {
    return Error{what + ": too short for CRC and counter"};
  }
  const std::uint32_t crc_length = p05 ? 16 : 8;
  const std::uint32_t counter_start = p05 ? 16 : 8;
  const std::uint32_t counter_length = p05 ? 8 : 4;
  bool crc = false, counter = false;
  for (const Signal& s : message.signals) {
    const bool intel_unsigned = s.byte_order == ByteOrder::kLittleEndian && !s.is_signed &&
                                s.value_type == ValueType::kInteger &&
                                s.mux_role == MuxRole::kPlain && s.factor == 1 && s.offset == 0;
    if (intel_unsigned && s.start_bit == 0 && s.length == crc_length) crc = true;
    if (intel_unsigned && s.start_bit == counter_start && s.length == counter_length) {
      counter = true;
    }
  }
  const std::string profile_name = ToString(*profile);
  if (!crc) {
    return Error{what + ": E2E " + profile_name + " needs a CRC signal at 0|" +
                 std::to_string(crc_length) + "@1+ (1,0)"};
  }
  if (!counter) {
    return Error{what + ": E2E " + profile_name + " needs a counter signal at " +
                 std::to_string(counter_start) + "|" + std::to_string(counter_length) +
                 "@1+ (1,0)"};
  }
  return Status::Ok();
}

Status E2eRefreshCrc(const Message& message, Frame& frame) {
  if (!message.e2e_data_id) return Error{message.name + ": not E2E-protected"};
  Expected<E2eProfile> profile = E2eProfileOf(message);
  if (!profile) return Error{profile.message()};
  if (frame.size < E2eHeaderSize(*profile)) {
    return Error{message.name + ": frame too short for E2E"};
  }
  const std::uint16_t crc = E2eComputeCrc(
      *profile, *message.e2e_data_id, std::span<const std::uint8_t>(frame.data.data(), frame.size));
  frame.data[0] = static_cast<std::uint8_t>(crc & 0xFF);
  if (*profile == E2eProfile::kP05) frame.data[1] = static_cast<std::uint8_t>(crc >> 8);
  return Status::Ok();
}

E2eProtector E2eProtectorFor(const Message& message, std::uint16_t data_id) {
  Expected<E2eProfile> profile = E2eProfileOf(message);
  return E2eProtector(profile ? *profile : E2eProfile::kP01, data_id);
}

E2eProtector::E2eProtector(E2eProfile profile, std::uint16_t data_id, std::uint8_t first_counter)
    : profile_(profile),
      data_id_(data_id),
      counter_(static_cast<std::uint8_t>(first_counter % E2eCounterModulo(profile))) {}

Status E2eProtector::Protect(Frame& frame) {
  const std::uint8_t header = E2eHeaderSize(profile_);
  if (frame.size < header) {
    return Error{"E2E protect " + FormatId(frame.id, frame.extended) + ": " +
                 std::to_string(frame.size) + " bytes, needs at least " + std::to_string(header)};
  }
  const std::span<const std::uint8_t> payload(frame.data.data(), frame.size);
  if (profile_ == E2eProfile::kP05) {
    frame.data[2] = counter_;
    const std::uint16_t crc = E2eComputeCrc(profile_, data_id_, payload);
    frame.data[0] = static_cast<std::uint8_t>(crc & 0xFF);
    frame.data[1] = static_cast<std::uint8_t>(crc >> 8);
  } else {
    frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0) | counter_);
    frame.data[0] = E2eCrc(data_id_, payload);
  }
  counter_ = static_cast<std::uint8_t>((counter_ + 1) % E2eCounterModulo(profile_));
  return Status::Ok();
}

}  // namespace activedoor::can
