#include "activedoor/can/e2e_protector.h"

#include "activedoor/can/crc8.h"

namespace activedoor::can {

std::uint8_t E2eCrc(std::uint16_t data_id, std::span<const std::uint8_t> payload) {
  const std::uint8_t id[2] = {static_cast<std::uint8_t>(data_id & 0xFF),
                              static_cast<std::uint8_t>(data_id >> 8)};
  std::uint8_t crc = Crc8SaeJ1850Raw(id, 0x00);
  if (payload.size() > 1) crc = Crc8SaeJ1850Raw(payload.subspan(1), crc);
  return crc;
}

Status ValidateE2eLayout(const Message& message) {
  const std::string what = message.name + " (" + Where(message) + ")";
  if (!message.e2e_data_id) return Error{what + ": not E2E-protected (no E2EDataId attribute)"};
  if (message.size < kE2eMinSize) return Error{what + ": too short for CRC and counter"};
  bool crc = false, counter = false;
  for (const Signal& s : message.signals) {
    const bool intel_unsigned = s.byte_order == ByteOrder::kLittleEndian && !s.is_signed &&
                                s.value_type == ValueType::kInteger &&
                                s.mux_role == MuxRole::kPlain && s.factor == 1 && s.offset == 0;
    if (intel_unsigned && s.start_bit == 0 && s.length == 8) crc = true;
    if (intel_unsigned && s.start_bit == 8 && s.length == 4) counter = true;
  }
  if (!crc) return Error{what + ": E2E needs a CRC signal at 0|8@1+ (1,0)"};
  if (!counter) return Error{what + ": E2E needs an alive counter signal at 8|4@1+ (1,0)"};
  return Status::Ok();
}

Status E2eRefreshCrc(const Message& message, Frame& frame) {
  if (!message.e2e_data_id) return Error{message.name + ": not E2E-protected"};
  if (frame.size < kE2eMinSize) return Error{message.name + ": frame too short for E2E"};
  frame.data[0] =
      E2eCrc(*message.e2e_data_id, std::span<const std::uint8_t>(frame.data.data(), frame.size));
  return Status::Ok();
}

E2eProtector::E2eProtector(std::uint16_t data_id, std::uint8_t first_counter)
    : data_id_(data_id), counter_(static_cast<std::uint8_t>(first_counter % kE2eCounterModulo)) {}

Status E2eProtector::Protect(Frame& frame) {
  if (frame.size < kE2eMinSize) {
    return Error{"E2E protect " + FormatId(frame.id, frame.extended) + ": " +
                 std::to_string(frame.size) + " bytes, needs at least 2"};
  }
  frame.data[1] = static_cast<std::uint8_t>((frame.data[1] & 0xF0) | counter_);
  frame.data[0] = E2eCrc(data_id_, std::span<const std::uint8_t>(frame.data.data(), frame.size));
  counter_ = static_cast<std::uint8_t>((counter_ + 1) % kE2eCounterModulo);
  return Status::Ok();
}

}  // namespace activedoor::can
