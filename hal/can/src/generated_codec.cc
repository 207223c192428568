#include "activedoor/can/generated_codec.h"

#include <cstdio>
#include <string>

#include "activedoor/can/codec.h"

namespace activedoor::can {
namespace {

std::string Text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

const char* ToText(ByteOrder order) {
  return order == ByteOrder::kLittleEndian ? "Intel (@1)" : "Motorola (@0)";
}

// The first difference between a signal of the database and the generated one, or "".
std::string Differs(const Signal& s, const SignalLayout& g) {
  auto both = [](const std::string& what, const std::string& db, const std::string& gen) {
    return what + " is " + db + " in the database, " + gen + " in the generated codec";
  };
  if (s.start_bit != g.start_bit) {
    return both("start bit", std::to_string(s.start_bit), std::to_string(g.start_bit));
  }
  if (s.length != g.length)
    return both("length", std::to_string(s.length), std::to_string(g.length));
  if (s.byte_order != g.byte_order)
    return both("byte order", ToText(s.byte_order), ToText(g.byte_order));
  if (s.is_signed != g.is_signed) {
    return both("sign", s.is_signed ? "signed" : "unsigned", g.is_signed ? "signed" : "unsigned");
  }
  if (s.value_type != g.value_type)
    return "value type (SIG_VALTYPE_) differs from the generated codec";
  if (s.factor != g.factor) return both("factor", Text(s.factor), Text(g.factor));
  if (s.offset != g.offset) return both("offset", Text(s.offset), Text(g.offset));
  if (s.minimum != g.minimum || s.maximum != g.maximum) {
    return both("range", "[" + Text(s.minimum) + "|" + Text(s.maximum) + "]",
                "[" + Text(g.minimum) + "|" + Text(g.maximum) + "]");
  }
  if (s.mux_role != g.mux_role || s.mux_value != g.mux_value) {
    return "multiplexing differs from the generated codec";
  }
  for (const ValueLabelLayout& label : g.labels) {
    const ValueLabel* found = s.FindLabel(label.raw);
    if (found == nullptr || found->label != label.label) {
      return s.name + " value " + std::to_string(label.raw) + " is " +
             (found ? "'" + found->label + "'" : std::string("missing")) + ", expected '" +
             label.label + "'";
    }
  }
  if (s.value_labels.size() != g.labels.size()) {
    return s.name + " has " + std::to_string(s.value_labels.size()) + " values, expected " +
           std::to_string(g.labels.size());
  }
  return "";
}

}  // namespace

Status CheckLayout(const Message& message, const MessageLayout& layout) {
  const std::string what = Where(message) + ": message " + message.name;
  const std::string generated =
      " (the codec was generated from " + std::string(layout.source) + ")";
  if (message.name != layout.name) return Error{what + " is not " + layout.name + generated};
  if (message.id != layout.id || message.extended != layout.extended) {
    return Error{what + " has id " + FormatId(message.id, message.extended) + ", expected " +
                 FormatId(layout.id, layout.extended) + generated};
  }
  if (message.fd != layout.fd || message.size != layout.size) {
    return Error{what + " is a " + std::to_string(message.size) + "-byte " +
                 (message.fd ? "CAN FD" : "classic CAN") + " frame, expected " +
                 std::to_string(layout.size) + "-byte " + (layout.fd ? "CAN FD" : "classic CAN") +
                 generated};
  }
  if (message.signals.size() != layout.signals.size()) {
    return Error{what + " has " + std::to_string(message.signals.size()) + " signals, expected " +
                 std::to_string(layout.signals.size()) + generated};
  }
  for (std::size_t i = 0; i < layout.signals.size(); ++i) {
    const Signal& s = message.signals[i];
    const SignalLayout& g = layout.signals[i];
    if (s.name != g.name) {
      return Error{what + ": signal " + std::to_string(i) + " is " + s.name + ", expected " +
                   g.name + generated};
    }
    if (std::string why = Differs(s, g); !why.empty()) {
      return Error{Where(message, s) + ": " + why};
    }
  }
  return Status::Ok();
}

Error DescribeUnpackError(const Message& message, const Frame& frame, const CodecResult& result) {
  DecodedMessage decoded;
  if (Status s = Decode(message, frame, decoded); !s) return Error{s.message()};
  return Error{message.name + " (" + Where(message) +
               "): the generated codec rejected the frame (status " +
               std::to_string(static_cast<int>(result.status)) + ", signal " +
               std::to_string(result.signal) + "), the signal database accepts it"};
}

Error DescribePackError(const Message& message, const CodecResult& result) {
  if (result.signal >= 0 && static_cast<std::size_t>(result.signal) < message.signals.size()) {
    Frame scratch;
    scratch.size = message.size;
    const Signal& signal = message.signals[static_cast<std::size_t>(result.signal)];
    if (Status s = PackSignal(message, signal, result.value, scratch); !s)
      return Error{s.message()};
    return Error{message.name + "." + signal.name + " (" + Where(message, signal) +
                 "): the generated codec rejected value " + std::to_string(result.value) +
                 ", the signal database accepts it"};
  }
  return Error{message.name + " (" + Where(message) + "): the generated codec rejected the values"};
}

}  // namespace activedoor::can
