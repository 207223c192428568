// Defaults, derived message fields, and the consistency checks after the last statement.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "activedoor/can/frame.h"
#include "bit_layout.h"
#include "dbc_parser_impl.h"

namespace activedoor::can::dbc {
namespace {

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void AddDefaults(const std::vector<AttributeDefinition>& definitions, ObjectType object,
                 std::vector<Attribute>& attributes) {
  for (const AttributeDefinition& d : definitions) {
    if (d.object != object || !d.default_value) continue;
    if (std::none_of(attributes.begin(), attributes.end(),
                     [&](auto& a) { return a.name == d.name; })) {
      attributes.push_back({d.name, *d.default_value});
    }
  }
}

const std::string* Text(const Attribute* attribute) {
  return attribute ? std::get_if<std::string>(&attribute->value) : nullptr;
}

bool KnownNode(const std::vector<Node>& nodes, const std::string& name) {
  return name == "Vector__XXX" ||
         std::any_of(nodes.begin(), nodes.end(), [&](auto& n) { return n.name == name; });
}

}  // namespace

bool Parser::ApplyDefaultsAndDerive() {
  AddDefaults(definitions_, ObjectType::kNetwork, network_attributes_);
  for (Message& message : messages_) {
    AddDefaults(definitions_, ObjectType::kMessage, message.attributes);
    for (Signal& signal : message.signals) {
      AddDefaults(definitions_, ObjectType::kSignal, signal.attributes);
      if (signal.minimum == 0 && signal.maximum == 0 && signal.factor != 0) {  // [0|0]: none
        detail::PhysicalLimits(signal, signal.minimum, signal.maximum);
      }
    }
    if (message.independent_signals) continue;
    if (!DeriveFrameFormat(message) || !FindMultiplexor(message)) return false;
    if (const std::optional<std::int64_t> cycle =
            AttributeInt(message.FindAttribute("GenMsgCycleTime"));
        cycle && *cycle > 0) {
      message.cycle_time_ms = *cycle;
    }
    if (const Attribute* id = message.FindAttribute("E2EDataId")) {
      const std::optional<std::int64_t> value = AttributeInt(id);
      if (value && *value >= 0 && *value <= 0xFFFF) {
        message.e2e_data_id = static_cast<std::uint16_t>(*value);
      } else if (!Problem(message.line, "message " + message.name,
                          "E2EDataId must be 0..65535 (the frame is read unprotected)")) {
        return false;
      }
    }
  }
  return true;
}

bool Parser::DeriveFrameFormat(Message& message) {
  const std::string what = "message " + message.name;
  if (const std::string* format = Text(message.FindAttribute("VFrameFormat"))) {
    const bool fd = format->size() > 3 && format->compare(format->size() - 3, 3, "_FD") == 0;
    const bool extended = format->rfind("Extended", 0) == 0;
    const bool standard = format->rfind("Standard", 0) == 0;
    if ((extended && !message.extended) || (standard && message.extended)) {
      if (!Problem(message.line, what,
                   "VFrameFormat " + *format + " does not match its " +
                       (message.extended ? "extended" : "standard") + " id (the id decides)")) {
        return false;
      }
    }
    message.fd = fd;
  }
  if (const Attribute* brs = message.FindAttribute("CANFD_BRS")) {
    const std::string* label = Text(brs);
    const std::optional<std::int64_t> number = AttributeInt(brs);
    message.bitrate_switch = (label && *label == "1") || (number && *number == 1);
    if (message.bitrate_switch && !message.fd) {
      message.bitrate_switch = false;
      if (!Problem(message.line, what, "CANFD_BRS set on a classic frame (ignored)")) return false;
    }
  }
  return true;
}

bool Parser::FindMultiplexor(Message& message) {
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const Signal& signal = message.signals[i];
    if (signal.mux_role != MuxRole::kMultiplexor) continue;
    const std::string what = "signal " + message.name + "." + signal.name;
    if (message.multiplexor) {
      if (!Problem(signal.line, what,
                   "a second multiplexor in the message (the first one, '" +
                       message.signals[*message.multiplexor].name + "', selects)")) {
        return false;
      }
      continue;
    }
    if (!detail::SignalFits(signal, message.size)) {
      // Reported by ValidateSignal; a multiplexor that cannot be read selects nothing.
      continue;
    }
    message.multiplexor = i;
  }
  return true;
}

bool Parser::Validate() {
  std::map<std::uint64_t, const Message*> ids;
  std::map<std::string, const Message*> names;
  for (const Message& message : messages_) {
    if (message.independent_signals) continue;  // a container, not a frame
    const std::string what = "message " + message.name;
    const std::uint64_t key = (static_cast<std::uint64_t>(message.extended) << 32) | message.id;
    if (auto [it, fresh] = ids.emplace(key, &message); !fresh) {
      if (!Problem(message.line, what,
                   "reuses id " + FormatId(message.id, message.extended) + " of " +
                       it->second->name + " (line " + std::to_string(it->second->line) +
                       "; frames decode as the first)")) {
        return false;
      }
    }
    if (auto [it, fresh] = names.emplace(message.name, &message); !fresh) {
      if (!Problem(message.line, what,
                   "name used twice (first at line " + std::to_string(it->second->line) + ")")) {
        return false;
      }
    }
    if (!ValidateMessage(message)) return false;
  }
  return true;
}

bool Parser::ValidateMessage(const Message& message) {
  const std::string what = "message " + message.name;
  if (message.id > (message.extended ? kMaxExtendedId : kMaxStandardId)) {
    if (!Problem(message.line, what,
                 "id " + FormatId(message.id, message.extended) + " does not fit " +
                     (message.extended ? "29" : "11") + " bits")) {
      return false;
    }
  }
  if (!IsValidSize(message.size, message.fd)) {
    if (!Problem(message.line, what,
                 std::to_string(message.size) + " bytes is not a valid " +
                     (message.fd ? "CAN FD length (0..8, 12, 16, 20, 24, 32, 48, 64)"
                                 : "classic CAN length; longer frames need BA_ \"VFrameFormat\" "
                                   "StandardCAN_FD / ExtendedCAN_FD"))) {
      return false;
    }
  }
  if (!KnownNode(nodes_, message.transmitter)) {
    if (!Problem(message.line, what,
                 "transmitter '" + message.transmitter + "' is not listed in BU_")) {
      return false;
    }
  }
  for (const Signal& signal : message.signals) {
    if (!ValidateSignal(message, signal)) return false;
  }
  return ValidateLayout(message);
}

bool Parser::ValidateSignal(const Message& message, const Signal& signal) {
  const std::string what = "signal " + message.name + "." + signal.name;
  std::string unknown;
  for (const std::string& receiver : signal.receivers) {
    if (!KnownNode(nodes_, receiver)) unknown += (unknown.empty() ? "'" : ", '") + receiver + "'";
  }
  if (!unknown.empty() &&
      !Problem(signal.line, what, "receiver " + unknown + " is not listed in BU_")) {
    return false;
  }
  if (!detail::SignalFits(signal, message.size)) {
    // Kept (the codec refuses it); the layout checks below cannot place it.
    return Problem(signal.line, what,
                   "start bit " + std::to_string(signal.start_bit) + ", " +
                       std::to_string(signal.length) + " bits, " +
                       (signal.byte_order == ByteOrder::kLittleEndian ? "Intel" : "Motorola") +
                       ", does not fit the " + std::to_string(message.size) + "-byte message");
  }
  if (signal.factor == 0 && !Problem(signal.line, what, "factor must not be 0")) return false;
  if (signal.mux_role == MuxRole::kMultiplexed && !message.multiplexor &&
      !Problem(signal.line, what,
               "multiplexed (m" + std::to_string(signal.mux_value) +
                   ") but the message has no multiplexor (M); never decoded")) {
    return false;
  }
  if (signal.mux_role == MuxRole::kMultiplexor &&
      (signal.value_type != ValueType::kInteger || signal.is_signed || signal.length > 32) &&
      !Problem(signal.line, what, "a multiplexor must be an unsigned integer of <= 32 bits")) {
    return false;
  }
  if (signal.minimum > signal.maximum &&
      !Problem(signal.line, what,
               "minimum " + Number(signal.minimum) + " > maximum " + Number(signal.maximum))) {
    return false;
  }
  if (signal.value_type != ValueType::kInteger) return true;
  double raw_min = 0, raw_max = 0, lo = 0, hi = 0;
  detail::RawLimits(signal, raw_min, raw_max);
  detail::PhysicalLimits(signal, lo, hi);
  const double slack =
      std::abs(signal.factor) * 1e-6 + 1e-12 * std::max(std::abs(lo), std::abs(hi));
  if ((signal.minimum < lo - slack || signal.maximum > hi + slack) &&
      !Problem(signal.line, what,
               "range [" + Number(signal.minimum) + "|" + Number(signal.maximum) +
                   "] cannot be represented in " + std::to_string(signal.length) +
                   (signal.is_signed ? " signed" : " unsigned") + " bits with factor " +
                   Number(signal.factor) + ", offset " + Number(signal.offset) +
                   " (representable [" + Number(lo) + "|" + Number(hi) + "])")) {
    return false;
  }
  for (const ValueLabel& label : signal.value_labels) {
    if (static_cast<double>(label.raw) < raw_min || static_cast<double>(label.raw) > raw_max) {
      if (!Problem(
              signal.line, what,
              "VAL_ raw value " + std::to_string(label.raw) + " does not fit the signal's bits")) {
        return false;
      }
    }
  }
  return true;
}

bool Parser::ValidateLayout(const Message& message) {
  // Plain signals and the multiplexor are always present; each mux value adds its own set.
  // Signals that do not fit the message were reported already and take no part.
  std::bitset<512> always;
  for (const Signal& signal : message.signals) {
    if (signal.mux_role == MuxRole::kMultiplexed || !detail::SignalFits(signal, message.size)) {
      continue;
    }
    const std::bitset<512> mask = detail::SignalMask(signal);
    if ((always & mask).any() && !Problem(signal.line, "signal " + message.name + "." + signal.name,
                                          "overlaps another signal of the message")) {
      return false;
    }
    always |= mask;
  }
  std::map<std::uint32_t, std::bitset<512>> by_value;
  for (const Signal& signal : message.signals) {
    if (signal.mux_role != MuxRole::kMultiplexed || !detail::SignalFits(signal, message.size)) {
      continue;
    }
    std::bitset<512>& used = by_value.try_emplace(signal.mux_value, always).first->second;
    const std::bitset<512> mask = detail::SignalMask(signal);
    if ((used & mask).any() && !Problem(signal.line,
                                        "signal " + message.name + "." + signal.name + " (m" +
                                            std::to_string(signal.mux_value) + ")",
                                        "overlaps another signal present with it")) {
      return false;
    }
    used |= mask;
  }
  if (message.multiplexor) {
    const Signal& mux = message.signals[*message.multiplexor];
    const double limit = std::ldexp(1.0, static_cast<int>(mux.length));
    for (const auto& [value, mask] : by_value) {
      if (static_cast<double>(value) >= limit &&
          !Problem(mux.line, "multiplexor " + message.name + "." + mux.name,
                   std::to_string(mux.length) + " bits cannot select m" + std::to_string(value))) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace activedoor::can::dbc
