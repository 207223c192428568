#include "activedoor/can/codec.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "bit_layout.h"

namespace activedoor::can {
namespace {

std::uint64_t Mask(std::uint32_t bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string Subject(const Message& message, const Signal& signal) {
  return message.name + "." + signal.name + " (" + Where(message, signal) + ")";
}

std::string Range(const Signal& signal) {
  return "[" + Number(signal.minimum) + "|" + Number(signal.maximum) + "]" +
         (signal.unit.empty() ? "" : " " + signal.unit);
}

// Slack for comparing a decoded value with the range: half a raw step covers rounding of
// DBC ranges written in decimal.
double Slack(const Signal& signal) {
  return signal.value_type == ValueType::kInteger ? std::abs(signal.factor) * 0.5 : 0.0;
}

bool Active(const Message& message, const Signal& signal, std::uint64_t mux_raw) {
  return signal.mux_role != MuxRole::kMultiplexed ||
         (message.multiplexor && signal.mux_value == mux_raw);
}

}  // namespace

std::uint64_t ExtractRaw(const Signal& signal, std::span<const std::uint8_t> data) {
  std::uint64_t value = 0;
  std::uint32_t remaining = signal.length;
  if (signal.byte_order == ByteOrder::kLittleEndian) {
    std::uint32_t bit = signal.start_bit;
    std::uint32_t shift = 0;
    while (remaining > 0) {
      const std::uint32_t offset = bit % 8;
      const std::uint32_t take = std::min(8 - offset, remaining);
      const std::uint64_t chunk = (data[bit / 8] >> offset) & Mask(take);
      value |= chunk << shift;
      shift += take;
      bit += take;
      remaining -= take;
    }
  } else {
    std::uint32_t byte = signal.start_bit / 8;
    std::uint32_t high = signal.start_bit % 8;  // highest bit of the signal left in this byte
    while (remaining > 0) {
      const std::uint32_t take = std::min(high + 1, remaining);
      const std::uint32_t low = high + 1 - take;
      const std::uint64_t chunk = (data[byte] >> low) & Mask(take);
      value = take >= 64 ? chunk : (value << take) | chunk;
      remaining -= take;
      ++byte;
      high = 7;
    }
  }
  return value;
}

void InsertRaw(const Signal& signal, std::uint64_t raw, std::span<std::uint8_t> data) {
  raw &= Mask(signal.length);
  std::uint32_t remaining = signal.length;
  if (signal.byte_order == ByteOrder::kLittleEndian) {
    std::uint32_t bit = signal.start_bit;
    while (remaining > 0) {
      const std::uint32_t offset = bit % 8;
      const std::uint32_t take = std::min(8 - offset, remaining);
      const auto field = static_cast<std::uint8_t>(Mask(take) << offset);
      auto& byte = data[bit / 8];
      byte = static_cast<std::uint8_t>((byte & ~field) | ((raw << offset) & field));
      raw >>= take;
      bit += take;
      remaining -= take;
    }
  } else {
    std::uint32_t byte = signal.start_bit / 8;
    std::uint32_t high = signal.start_bit % 8;
    while (remaining > 0) {
      const std::uint32_t take = std::min(high + 1, remaining);
      const std::uint32_t low = high + 1 - take;
      const std::uint64_t chunk = (raw >> (remaining - take)) & Mask(take);
      const auto field = static_cast<std::uint8_t>(Mask(take) << low);
      auto& b = data[byte];
      b = static_cast<std::uint8_t>((b & ~field) | ((chunk << low) & field));
      remaining -= take;
      ++byte;
      high = 7;
    }
  }
}

Status PackSignal(const Message& message, const Signal& signal, double physical, Frame& frame) {
  if (!std::isfinite(physical) || physical < signal.minimum || physical > signal.maximum) {
    return Error{Subject(message, signal) + ": value " + Number(physical) + " outside " +
                 Range(signal)};
  }
  if (!detail::SignalFits(signal, frame.size)) {
    return Error{Subject(message, signal) + ": does not fit a " + std::to_string(frame.size) +
                 "-byte frame"};
  }
  const double scaled = (physical - signal.offset) / signal.factor;
  std::uint64_t raw = 0;
  switch (signal.value_type) {
    case ValueType::kFloat32:
      // A double beyond the float range has no float: the conversion would be undefined.
      if (!(std::abs(scaled) <= std::numeric_limits<float>::max())) {
        return Error{Subject(message, signal) + ": value " + Number(physical) + " needs raw " +
                     Number(scaled) + ", outside the float32 range"};
      }
      raw = std::bit_cast<std::uint32_t>(static_cast<float>(scaled));
      break;
    case ValueType::kFloat64:
      raw = std::bit_cast<std::uint64_t>(scaled);
      break;
    case ValueType::kInteger: {
      // Exclusive upper bounds are powers of two, exact in a double even for 64 bits.
      const int bits = static_cast<int>(signal.length);
      const double low = signal.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
      const double high = signal.is_signed ? std::ldexp(1.0, bits - 1) : std::ldexp(1.0, bits);
      const double rounded = std::nearbyint(scaled);
      if (!(rounded >= low && rounded < high)) {
        return Error{Subject(message, signal) + ": value " + Number(physical) + " needs raw " +
                     Number(rounded) + ", outside the " + std::to_string(signal.length) +
                     "-bit raw range"};
      }
      raw = signal.is_signed ? static_cast<std::uint64_t>(static_cast<std::int64_t>(rounded))
                             : static_cast<std::uint64_t>(rounded);
      break;
    }
  }
  InsertRaw(signal, raw, std::span<std::uint8_t>(frame.data.data(), frame.size));
  return Status::Ok();
}

Expected<double> UnpackSignal(const Message& message, const Signal& signal, const Frame& frame) {
  if (!detail::SignalFits(signal, frame.size)) {
    return Error{Subject(message, signal) + ": not inside a " + std::to_string(frame.size) +
                 "-byte frame"};
  }
  const std::uint64_t raw =
      ExtractRaw(signal, std::span<const std::uint8_t>(frame.data.data(), frame.size));
  double physical = 0;
  std::int64_t raw_signed = 0;
  switch (signal.value_type) {
    case ValueType::kFloat32:
      physical = static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)));
      break;
    case ValueType::kFloat64:
      physical = std::bit_cast<double>(raw);
      break;
    case ValueType::kInteger:
      if (signal.is_signed && signal.length < 64 && (raw >> (signal.length - 1)) & 1) {
        raw_signed = static_cast<std::int64_t>(raw | ~Mask(signal.length));
      } else {
        raw_signed = static_cast<std::int64_t>(raw);
      }
      physical = signal.is_signed ? static_cast<double>(raw_signed) : static_cast<double>(raw);
      break;
  }
  if (signal.value_type != ValueType::kInteger && !std::isfinite(physical)) {
    return Error{Subject(message, signal) + ": raw value is not a finite number"};
  }
  physical = physical * signal.factor + signal.offset;
  const double slack = Slack(signal);
  if (physical < signal.minimum - slack || physical > signal.maximum + slack) {
    return Error{Subject(message, signal) + ": raw " +
                 (signal.is_signed ? std::to_string(raw_signed) : std::to_string(raw)) + " -> " +
                 Number(physical) + " outside " + Range(signal)};
  }
  if (!signal.value_labels.empty() && signal.value_type == ValueType::kInteger &&
      signal.FindLabel(signal.is_signed ? raw_signed : static_cast<std::int64_t>(raw)) == nullptr) {
    return Error{Subject(message, signal) + ": raw " + std::to_string(raw) +
                 " is none of the values VAL_ defines"};
  }
  return physical;
}

Expected<Frame> Encode(const Message& message, std::span<const double> values) {
  if (values.size() != message.signals.size()) {
    return Error{message.name + " (" + Where(message) + "): " + std::to_string(values.size()) +
                 " values for " + std::to_string(message.signals.size()) + " signals"};
  }
  Frame frame;
  frame.id = message.id;
  frame.extended = message.extended;
  frame.fd = message.fd;
  frame.bitrate_switch = message.bitrate_switch;
  frame.size = message.size;
  std::uint64_t mux_raw = 0;
  if (message.multiplexor) {
    const Signal& mux = message.signals[*message.multiplexor];
    if (Status s = PackSignal(message, mux, values[*message.multiplexor], frame); !s) {
      return Error{s.message()};
    }
    mux_raw = ExtractRaw(mux, std::span<const std::uint8_t>(frame.data.data(), frame.size));
  }
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const Signal& signal = message.signals[i];
    if (signal.mux_role == MuxRole::kMultiplexor || !Active(message, signal, mux_raw)) continue;
    if (Status s = PackSignal(message, signal, values[i], frame); !s) return Error{s.message()};
  }
  return frame;
}

Status Decode(const Message& message, const Frame& frame, DecodedMessage& out) {
  if (frame.id != message.id || frame.extended != message.extended) {
    return Error{message.name + " (" + Where(message) + "): frame " +
                 FormatId(frame.id, frame.extended) + " is not " +
                 FormatId(message.id, message.extended)};
  }
  if (frame.fd != message.fd) {
    return Error{message.name + " (" + Where(message) + "): frame " +
                 FormatId(frame.id, frame.extended) + " is " +
                 (frame.fd ? "CAN FD" : "classic CAN") + ", the database says " +
                 (message.fd ? "CAN FD" : "classic CAN")};
  }
  if (frame.size != message.size) {
    return Error{message.name + " (" + Where(message) + "): frame " +
                 FormatId(frame.id, frame.extended) + " has " + std::to_string(frame.size) +
                 " bytes, the database says " + std::to_string(message.size)};
  }
  out.values.assign(message.signals.size(), 0.0);
  out.present.assign(message.signals.size(), 0);
  std::uint64_t mux_raw = 0;
  bool mux_selects = true;
  if (message.multiplexor) {
    const Signal& mux = message.signals[*message.multiplexor];
    mux_raw = ExtractRaw(mux, std::span<const std::uint8_t>(frame.data.data(), frame.size));
    // A value no signal uses is valid only if VAL_ names it (e.g. mode "Off"), which the
    // multiplexor's own raw check below verifies.
    mux_selects = !mux.value_labels.empty();
    for (const Signal& s : message.signals) {
      if (s.mux_role == MuxRole::kMultiplexed && s.mux_value == mux_raw) mux_selects = true;
    }
    if (!mux_selects) {
      return Error{Subject(message, mux) + ": multiplexor value " + std::to_string(mux_raw) +
                   " selects no signal"};
    }
  }
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const Signal& signal = message.signals[i];
    if (!Active(message, signal, mux_raw)) continue;
    Expected<double> value = UnpackSignal(message, signal, frame);
    if (!value) return Error{value.message()};
    out.values[i] = *value;
    out.present[i] = 1;
  }
  return Status::Ok();
}

}  // namespace activedoor::can
