// What the codecs generated from a DBC file (hal/can/codegen, e.g. activedoor/can/door_codec.h)
// share: their result codes and the layout each generated message was compiled from.
//
// A generated Unpack checks exactly what Decode (codec.h) checks, in the same order: id and
// format, length, a multiplexor value that selects nothing, then each present signal's raw
// value (finite float, range with half a raw step of slack, VAL_ labels). A generated Pack
// checks what Encode checks: the physical range, then the raw range of the signal's bits.
// Both report what failed and which signal (its index in the DBC's signal order); the words
// of a message come from the generic codec (DescribeUnpackError), so both paths read alike.
#pragma once

#include <cstdint>
#include <span>

#include "activedoor/can/database.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

enum class CodecStatus : std::uint8_t {
  kOk,
  kWrongId,        // id or standard/extended differ
  kWrongFormat,    // CAN vs CAN FD
  kWrongSize,      // payload length differs from the DBC
  kNoMultiplexed,  // the multiplexor's value selects no signal and VAL_ does not name it
  kOutOfRange,     // unpack: raw value outside range or labels; pack: physical value outside
  kRawOverflow,    // pack: the scaled value does not fit the signal's bits (or float32)
};

struct CodecResult {
  CodecStatus status = CodecStatus::kOk;
  std::int16_t signal = -1;  // index in the message's signals, for signal errors
  double value = 0.0;        // pack: the physical value that failed
  explicit operator bool() const { return status == CodecStatus::kOk; }
};

struct ValueLabelLayout {
  std::int64_t raw;
  const char* label;
};

// A signal as the generator saw it (the fields of can::Signal the bits and scaling depend on).
struct SignalLayout {
  const char* name;
  std::uint32_t start_bit;
  std::uint32_t length;
  ByteOrder byte_order;
  bool is_signed;
  ValueType value_type;
  double factor, offset, minimum, maximum;
  MuxRole mux_role;
  std::uint32_t mux_value;
  std::span<const ValueLabelLayout> labels;
};

struct MessageLayout {
  const char* name;
  std::uint32_t id;
  bool extended, fd;
  std::uint8_t size;
  std::span<const SignalLayout> signals;
  const char* source;  // "hal/door.dbc:57": where the generator read it
};

// One generated message codec in the generic codec's terms: one double per signal in DBC
// order, as Encode and Decode take them (the <codec>_testing library lists every message), so
// a test can hold both codecs side by side.
struct GeneratedMessage {
  const char* name;
  const MessageLayout& (*layout)();
  // Unpacks into values[i] / present[i] per signal (sized like the message's signals).
  CodecResult (*unpack)(const Frame& frame, std::span<double> values,
                        std::span<std::uint8_t> present);
  // Packs; a value the struct member cannot hold is kOutOfRange (it is outside the DBC range).
  CodecResult (*pack)(std::span<const double> values, Frame& frame);
};

// Ok if `message` (from the database loaded at run time) has exactly the layout the codec was
// generated from: same id, format, size, and per signal the same name, bits, byte order, sign,
// type, factor, offset, range, multiplexing and value labels. Otherwise an error naming the
// message (file:line), the signal and what differs, e.g.
//   edited.dbc:140: DoorLockSt_LatchState value 2 is 'Releasing', expected 'MainLatch'
Status CheckLayout(const Message& message, const MessageLayout& layout);

// The generic codec's message for a frame a generated Unpack rejected (Decode's own words);
// an error saying the two codecs disagree if Decode accepts the frame.
Error DescribeUnpackError(const Message& message, const Frame& frame, const CodecResult& result);
// The generic codec's message for a value a generated Pack rejected (PackSignal's words).
Error DescribePackError(const Message& message, const CodecResult& result);

}  // namespace activedoor::can
