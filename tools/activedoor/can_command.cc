#include "can_command.h"

#include <poll.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <ostream>
#include <span>
#include <string_view>

#include "activedoor/can/can_socket.h"
#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"

namespace activedoor::tools {
namespace {

constexpr const char* kUsage =
    "usage: activedoor can dump [--interface I] [--dbc F] [--count N] [--timeout S]\n"
    "       activedoor can send <Message.Signal=value ...> [--interface I] [--dbc F] "
    "[--counter N]\n"
    "       activedoor can check <FILE.dbc> [--strict]";

struct CanArgs {
  std::string interface = "vcan0";
  std::string dbc = ACTIVEDOOR_DEFAULT_DBC;
  long count = 0;                   // dump: 0 = unlimited
  std::optional<double> timeout_s;  // dump
  long counter = 0;                 // send: E2E alive counter
  std::vector<std::string> words;   // send: assignments and message names; check: the file
  bool strict = false;              // check: every warning is an error
};

int Usage(std::ostream& err, const std::string& why) {
  err << "activedoor can: " << why << "\n" << kUsage << "\n";
  return 2;
}

int Fail(std::ostream& err, const std::string& why, int code) {
  err << "activedoor can: " << why << "\n";
  return code;
}

bool ParseLong(const std::string& text, long min, long max, long& value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && value >= min && value <= max;
}

std::optional<double> ParseDouble(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string Hex(std::span<const std::uint8_t> bytes) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(b, sizeof b, "%02X", bytes[i]);
    if (i != 0) s += ' ';
    s += b;
  }
  return s;
}

std::span<const std::uint8_t> Payload(const can::Frame& frame) {
  return {frame.data.data(), frame.size};
}

std::string_view Prefix(std::string_view name) {
  const auto underscore = name.find('_');
  if (underscore == std::string_view::npos || underscore + 1 == name.size()) return {};
  return name.substr(0, underscore + 1);
}

// "DoorSensorFast_HingeAngle" -> "HingeAngle": a CamelCase prefix that every signal of the
// message shares (the door database's convention) adds nothing on one line. Other databases
// keep full names ("STEER_ANGLE" stays).
std::string_view ShortName(const can::Message& message, std::string_view name) {
  const std::string_view prefix = Prefix(name);
  if (prefix.empty() ||
      std::none_of(prefix.begin(), prefix.end(), [](char c) { return c >= 'a' && c <= 'z'; })) {
    return name;
  }
  for (const can::Signal& s : message.signals) {
    if (Prefix(s.name) != prefix) return name;
  }
  return name.substr(prefix.size());
}

// The first two signals of a protected message are its CRC and counter (ValidateE2eLayout).
bool IsE2eField(const can::Message& message, std::size_t index) {
  return message.e2e_data_id && index < 2;
}

// ---- dump ----------------------------------------------------------------------------------

std::uint64_t Key(const can::Frame& frame) {
  return (static_cast<std::uint64_t>(frame.extended) << 32) | frame.id;
}

// Per-frame E2E status; `last` holds the counter of the previous CRC-valid frame per id.
std::string E2eText(const can::Message& message, const can::Frame& frame,
                    std::map<std::uint64_t, std::uint8_t>& last) {
  auto profile = can::E2eProfileOf(message);
  if (!profile) return "E2E error (" + profile.message() + ")";
  if (frame.fd != message.fd) return "E2E error (wrong frame format)";
  if (frame.size != message.size) return "E2E error (wrong length)";
  const std::uint16_t want = can::E2eComputeCrc(*profile, *message.e2e_data_id, Payload(frame));
  const std::uint16_t got = can::E2eReadCrc(*profile, Payload(frame));
  if (got != want) {
    char text[64];
    const int digits = *profile == can::E2eProfile::kP05 ? 4 : 2;
    std::snprintf(text, sizeof text, "E2E CRC error (0x%0*X, want 0x%0*X)", digits, got, digits,
                  want);
    return text;
  }
  const int modulo = can::E2eCounterModulo(*profile);
  const std::uint8_t counter = can::E2eReadCounter(*profile, Payload(frame));
  if (counter >= modulo) {
    return "E2E wrong counter (" + std::to_string(counter) + " is invalid)";
  }
  const auto previous = last.find(Key(frame));
  const std::optional<std::uint8_t> before =
      previous == last.end() ? std::nullopt : std::optional(previous->second);
  last[Key(frame)] = counter;
  if (before) {
    const int expected = (*before + 1) % modulo;
    if (counter != expected) {
      return "E2E wrong counter (" + std::to_string(counter) + ", want " +
             std::to_string(expected) + ")";
    }
  }
  return "E2E ok (counter " + std::to_string(counter) + ")";
}

// Raw bits of a fitting signal -> physical value, without the codec's range and label checks.
double PhysicalOf(const can::Signal& signal, std::uint64_t raw) {
  double value = 0;
  switch (signal.value_type) {
    case can::ValueType::kFloat32:
      value = static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)));
      break;
    case can::ValueType::kFloat64:
      value = std::bit_cast<double>(raw);
      break;
    case can::ValueType::kInteger:
      if (signal.is_signed && signal.length < 64 && ((raw >> (signal.length - 1)) & 1) != 0) {
        value = static_cast<double>(static_cast<std::int64_t>(raw | (~0ull << signal.length)));
      } else {
        value = signal.is_signed ? static_cast<double>(static_cast<std::int64_t>(raw))
                                 : static_cast<double>(raw);
      }
      break;
  }
  return value * signal.factor + signal.offset;
}

std::string SignalText(const can::Message& message, const can::Signal& signal, double value) {
  std::string text = " " + std::string(ShortName(message, signal.name)) + "=" + Number(value);
  if (!signal.unit.empty()) text += " " + signal.unit;
  if (signal.factor != 0) {
    const double raw = std::nearbyint((value - signal.offset) / signal.factor);
    if (std::abs(raw) < 9e18) {
      if (const can::ValueLabel* label = signal.FindLabel(static_cast<std::int64_t>(raw))) {
        text += " (" + label->label + ")";
      }
    }
  }
  return text;
}

// A frame the codec refuses (a value outside the DBC's range, a raw value VAL_ does not name, a
// multiplexor value that selects nothing): every readable signal anyway, the refused ones
// marked, so that a production bus can be read with an imperfect database.
std::string LenientSignals(const can::Message& message, const can::Frame& frame) {
  const std::span<const std::uint8_t> data(frame.data.data(), frame.size);
  std::optional<std::uint64_t> mux_raw;
  if (message.multiplexor) {
    mux_raw = can::ExtractRaw(message.signals[*message.multiplexor], data);
  }
  std::string text;
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    const can::Signal& signal = message.signals[i];
    if (IsE2eField(message, i)) continue;
    if (signal.mux_role == can::MuxRole::kMultiplexed &&
        (!mux_raw || *mux_raw != signal.mux_value)) {
      continue;
    }
    if (!can::SignalFits(signal, frame.size)) {
      text += " " + std::string(ShortName(message, signal.name)) + "=? (not in the frame)";
      continue;
    }
    const double value = PhysicalOf(signal, can::ExtractRaw(signal, data));
    text += SignalText(message, signal, value);
    if (value < signal.minimum || value > signal.maximum) {
      text += " (outside [" + Number(signal.minimum) + "|" + Number(signal.maximum) + "])";
    }
  }
  return text;
}

}  // namespace

std::string DumpLine(const can::Database& db, const can::Frame& frame,
                     std::map<std::uint64_t, std::uint8_t>& e2e_last) {
  std::string line = can::FormatId(frame.id, frame.extended);
  const can::Message* message = db.FindMessage(frame.id, frame.extended);
  if (message == nullptr) {
    return line + " [" + std::to_string(frame.size) + "] " + Hex(Payload(frame)) + "  (unknown id)";
  }
  line += " " + message->name + " ";
  if (frame.fd != message->fd) {
    line += std::string(frame.fd ? "[FD frame" : "[classic frame") + ", the DBC says " +
            (message->fd ? "FD]" : "classic]");
  }
  can::DecodedMessage decoded;
  if (frame.size != message->size) {
    line += " [" + std::to_string(frame.size) + "] " + Hex(Payload(frame)) + "  (the DBC says " +
            std::to_string(message->size) + " bytes)";
  } else if (auto s = can::Decode(*message, frame, decoded); !s) {
    line += LenientSignals(*message, frame) + "  [" + s.message() + "]";
  } else {
    for (std::size_t i = 0; i < message->signals.size(); ++i) {
      if (!decoded.present[i] || IsE2eField(*message, i)) continue;
      line += SignalText(*message, message->signals[i], decoded.values[i]);
    }
  }
  if (message->e2e_data_id) line += "  " + E2eText(*message, frame, e2e_last);
  return line;
}

namespace {

int Dump(const CanArgs& a, const can::Database& db, std::ostream& out, std::ostream& err) {
  auto socket = can::CanSocket::Open(a.interface);
  if (!socket) return Fail(err, socket.message(), 1);
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      a.timeout_s ? std::optional(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(*a.timeout_s)))
                  : std::nullopt;
  std::map<std::uint64_t, std::uint8_t> last;
  long frames = 0;
  while (a.count == 0 || frames < a.count) {
    auto received = socket->Receive();
    if (!received) return Fail(err, received.message(), 1);
    if (*received) {
      const can::ReceivedFrame& r = **received;
      if (r.is_error()) {
        out << "error frame: " << can::Describe(*r.error) << std::endl;
        continue;
      }
      out << DumpLine(db, r.frame, last) << std::endl;
      ++frames;
      continue;
    }
    int wait_ms = -1;
    if (deadline) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(*deadline - Clock::now());
      if (left.count() <= 0) break;
      wait_ms = static_cast<int>(std::min<std::int64_t>(left.count(), 1000));
    }
    pollfd p{.fd = socket->native_handle(), .events = POLLIN, .revents = 0};
    (void)poll(&p, 1, wait_ms);
  }
  if (a.count != 0 && frames < a.count) {
    return Fail(err,
                "timeout: " + std::to_string(frames) + " of " + std::to_string(a.count) +
                    " frames on " + a.interface + " within " + Number(*a.timeout_s) + " s",
                1);
  }
  return 0;
}

// ---- check ---------------------------------------------------------------------------------

int Check(const CanArgs& a, std::ostream& out, std::ostream& err) {
  const std::string& path = a.words.front();
  auto db = can::LoadDbc(path, {.strict = a.strict});
  if (!db) return Fail(err, db.message(), 1);
  std::size_t signals = 0, multiplexed = 0;
  for (const can::Message& m : db->messages()) {
    signals += m.signals.size();
    for (const can::Signal& s : m.signals) multiplexed += s.mux_role == can::MuxRole::kMultiplexed;
  }
  for (const std::string& warning : db->warnings()) out << warning << "\n";
  out << path << ": " << db->messages().size() << " messages, " << signals << " signals ("
      << multiplexed << " multiplexed), " << db->nodes().size() << " nodes; "
      << db->warnings().size() << (db->warnings().size() == 1 ? " warning" : " warnings") << "\n";
  return 0;
}

// ---- send ----------------------------------------------------------------------------------

std::string SignalList(const can::Message& message) {
  std::string list;
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    if (IsE2eField(message, i)) continue;
    if (!list.empty()) list += ", ";
    list += ShortName(message, message.signals[i].name);
  }
  return list;
}

// The index of `name` in `message`: the full signal name, or the name without its prefix.
std::optional<std::size_t> FindSignal(const can::Message& message, std::string_view name) {
  if (auto index = message.SignalIndex(name)) return index;
  for (std::size_t i = 0; i < message.signals.size(); ++i) {
    if (ShortName(message, message.signals[i].name) == name) return i;
  }
  return std::nullopt;
}

// A number, or a VAL_ label of the signal (returned as its physical value).
std::optional<double> ParseValue(const can::Signal& signal, const std::string& text) {
  if (auto v = ParseDouble(text)) return v;
  for (const can::ValueLabel& label : signal.value_labels) {
    if (label.label == text) return static_cast<double>(label.raw) * signal.factor + signal.offset;
  }
  return std::nullopt;
}

double MuxPhysical(const can::Signal& mux, std::uint32_t raw) {
  return static_cast<double>(raw) * mux.factor + mux.offset;
}

// Builds the frame the words describe; errors are usage errors, one line naming the culprit.
can::Expected<can::Frame> BuildFrame(const CanArgs& a, const can::Database& db) {
  const can::Message* message = nullptr;
  std::vector<std::optional<double>> chosen;
  std::optional<std::size_t> mux_from;  // the multiplexed signal that selects the multiplexor
  for (const std::string& word : a.words) {
    const auto eq = word.find('=');
    const std::string lhs = word.substr(0, eq);
    const auto dot = lhs.find('.');
    const std::string message_name = lhs.substr(0, dot);
    const can::Message* m = db.FindMessage(message_name);
    if (m == nullptr) {
      return can::Error{"no message '" + message_name + "' in " + a.dbc + " (in '" + word + "')"};
    }
    if (message != nullptr && m != message) {
      return can::Error{"one message per send: '" + word + "' is not of " + message->name};
    }
    if (message == nullptr) {
      message = m;
      chosen.assign(m->signals.size(), std::nullopt);
    }
    if (eq == std::string::npos && dot == std::string::npos) continue;  // the message alone
    if (eq == std::string::npos || dot == std::string::npos) {
      return can::Error{"'" + word + "' is not Message.Signal=value"};
    }
    const std::string signal_name = lhs.substr(dot + 1);
    const auto index = FindSignal(*m, signal_name);
    if (!index) {
      return can::Error{m->name + " has no signal '" + signal_name +
                        "' (signals: " + SignalList(*m) + ")"};
    }
    const can::Signal& signal = m->signals[*index];
    if (IsE2eField(*m, *index)) {
      return can::Error{m->name + "." + signal_name +
                        " is written by the E2E protection (set the counter with --counter)"};
    }
    if (chosen[*index]) return can::Error{m->name + "." + signal_name + " is set twice"};
    const std::string text = word.substr(eq + 1);
    const auto value = ParseValue(signal, text);
    if (!value) {
      std::string labels;
      for (const auto& l : signal.value_labels) labels += (labels.empty() ? "" : ", ") + l.label;
      return can::Error{m->name + "." + signal_name + ": '" + text + "' is not a number" +
                        (labels.empty() ? std::string() : " or one of " + labels)};
    }
    if (*value < signal.minimum || *value > signal.maximum) {
      return can::Error{m->name + "." + signal_name + "=" + text + " is outside [" +
                        Number(signal.minimum) + ", " + Number(signal.maximum) + "]" +
                        (signal.unit.empty() ? "" : " " + signal.unit) + " (" +
                        can::Where(*m, signal) + ")"};
    }
    chosen[*index] = *value;
    if (signal.mux_role == can::MuxRole::kMultiplexed) {
      if (mux_from && m->signals[*mux_from].mux_value != signal.mux_value) {
        return can::Error{m->name + ": " + std::string(ShortName(*m, m->signals[*mux_from].name)) +
                          " and " + signal_name + " are in different multiplexed pages"};
      }
      mux_from = *index;
    }
  }
  if (message == nullptr) return can::Error{"send needs Message.Signal=value or a message name"};

  if (message->multiplexor && mux_from) {
    const can::Signal& mux = message->signals[*message->multiplexor];
    const can::Signal& by = message->signals[*mux_from];
    const double want = MuxPhysical(mux, by.mux_value);
    auto& set = chosen[*message->multiplexor];
    if (set && *set != want) {
      return can::Error{message->name + ": " + std::string(ShortName(*message, mux.name)) + "=" +
                        Number(*set) + " does not select " +
                        std::string(ShortName(*message, by.name)) + " (needs " + Number(want) +
                        ")"};
    }
    set = want;
  }
  std::vector<double> values(message->signals.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const can::Signal& s = message->signals[i];
    values[i] = chosen[i] ? *chosen[i] : std::clamp(0.0, s.minimum, s.maximum);
  }
  auto frame = can::Encode(*message, values);
  if (!frame) return frame;
  if (message->e2e_data_id) {
    if (auto layout = can::ValidateE2eLayout(*message); !layout) {
      return can::Error{layout.message()};
    }
    auto profile = can::E2eProfileOf(*message);
    if (a.counter >= can::E2eCounterModulo(*profile)) {
      return can::Error{"--counter " + std::to_string(a.counter) + " is beyond the " +
                        can::ToString(*profile) + " counter of " + message->name};
    }
    can::E2eProtector protector(*profile, *message->e2e_data_id,
                                static_cast<std::uint8_t>(a.counter));
    if (auto s = protector.Protect(*frame); !s) return can::Error{s.message()};
  }
  return frame;
}

int Send(const CanArgs& a, const can::Database& db, std::ostream& out, std::ostream& err) {
  auto frame = BuildFrame(a, db);
  if (!frame) return Fail(err, frame.message(), 2);
  auto socket = can::CanSocket::Open(a.interface);
  if (!socket) return Fail(err, socket.message(), 1);
  auto sent = socket->Send(*frame);
  if (!sent) return Fail(err, sent.message(), 1);
  if (*sent == can::SendOutcome::kWouldBlock) {
    return Fail(err, "transmit queue of " + a.interface + " is full", 1);
  }
  const can::Message* message = db.FindMessage(frame->id, frame->extended);
  out << "sent " << can::FormatId(frame->id, frame->extended) << " " << message->name << " ["
      << static_cast<int>(frame->size) << "] " << Hex(Payload(*frame)) << (frame->fd ? " (FD)" : "")
      << " on " << a.interface << "\n";
  return 0;
}

}  // namespace

int CanCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) return Usage(err, "missing subcommand");
  const std::string& sub = args[0];
  if (sub == "-h" || sub == "--help" || sub == "help") {
    out << kUsage << "\n";
    return 0;
  }
  if (sub != "dump" && sub != "send" && sub != "check") {
    return Usage(err, "unknown subcommand '" + sub + "'");
  }

  CanArgs a;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word.rfind("--", 0) != 0) {
      if (sub == "dump" || (sub == "check" && !a.words.empty())) {
        return Usage(err, "unexpected argument '" + word + "'");
      }
      a.words.push_back(word);
      continue;
    }
    if (word == "--strict" && sub == "check") {
      a.strict = true;
      continue;
    }
    if (sub == "check") return Usage(err, "unknown option '" + word + "' for check");
    if (i + 1 == args.size()) return Usage(err, word + " needs a value");
    const std::string& value = args[++i];
    if (word == "--interface") {
      a.interface = value;
    } else if (word == "--dbc") {
      a.dbc = value;
    } else if (word == "--count" && sub == "dump") {
      if (!ParseLong(value, 1, 1L << 40, a.count)) {
        return Usage(err, "--count '" + value + "' is not >= 1");
      }
    } else if (word == "--timeout" && sub == "dump") {
      a.timeout_s = ParseDouble(value);
      if (!a.timeout_s || *a.timeout_s < 0 || *a.timeout_s > 86400) {
        return Usage(err, "--timeout '" + value + "' is not seconds 0..86400");
      }
    } else if (word == "--counter" && sub == "send") {
      if (!ParseLong(value, 0, 255, a.counter)) {
        return Usage(err, "--counter '" + value + "' is not an E2E counter 0..255");
      }
    } else {
      return Usage(err, "unknown option '" + word + "' for " + sub);
    }
  }
  if (sub == "send" && a.words.empty()) return Usage(err, "send needs Message.Signal=value");
  if (sub == "check") {
    if (a.words.empty()) return Usage(err, "check needs a DBC file");
    return Check(a, out, err);
  }

  // Any vehicle's database: a tolerant load, its warnings summed up once (can check lists them).
  auto db = can::LoadDbc(a.dbc);
  if (!db) return Fail(err, db.message(), 2);
  if (!db->warnings().empty()) {
    err << "activedoor can: " << a.dbc << ": " << db->warnings().size()
        << " warnings (activedoor can check " << a.dbc << " lists them)\n";
  }
  return sub == "dump" ? Dump(a, *db, out, err) : Send(a, *db, out, err);
}

}  // namespace activedoor::tools
