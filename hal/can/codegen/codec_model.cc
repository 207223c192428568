#include "codec_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace activedoor::can::codegen {
namespace {

// "Drive1Cmd_TorqueSetpoint" -> "TorqueSetpoint": the message prefix goes.
std::string Stem(const std::string& signal_name) {
  const auto at = signal_name.find('_');
  return at == std::string::npos || at + 1 == signal_name.size() ? signal_name
                                                                 : signal_name.substr(at + 1);
}

std::string Identifier(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') out += c;
  }
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "v" + out;
  // A signal called "Double" or "Switch" must not become a keyword.
  static const std::set<std::string> kKeywords = {
      "alignas",   "alignof",   "and",       "asm",      "auto",     "bool",     "break",
      "case",      "catch",     "char",      "class",    "concept",  "const",    "consteval",
      "constexpr", "constinit", "continue",  "default",  "delete",   "do",       "double",
      "else",      "enum",      "explicit",  "export",   "extern",   "false",    "float",
      "for",       "friend",    "goto",      "if",       "inline",   "int",      "long",
      "mutable",   "namespace", "new",       "noexcept", "not",      "nullptr",  "operator",
      "or",        "private",   "protected", "public",   "register", "requires", "return",
      "short",     "signed",    "sizeof",    "static",   "struct",   "switch",   "template",
      "this",      "throw",     "true",      "try",      "typedef",  "typeid",   "typename",
      "union",     "unsigned",  "using",     "virtual",  "void",     "volatile", "while",
      "xor"};
  if (kKeywords.count(out) != 0) out += "_";
  return out;
}

// "TorqueSetpoint" -> "torque_setpoint".
std::string Snake(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const auto c = static_cast<unsigned char>(camel[i]);
    if (std::isupper(c)) {
      const bool after_word = i > 0 && (std::islower(static_cast<unsigned char>(camel[i - 1])) ||
                                        std::isdigit(static_cast<unsigned char>(camel[i - 1])));
      if (after_word) out += '_';
      out += static_cast<char>(std::tolower(c));
    } else {
      out += static_cast<char>(c);
    }
  }
  return Identifier(out);
}

bool Integral(double v) { return std::isfinite(v) && std::floor(v) == v && std::abs(v) < 1e15; }

std::string IntType(double lo, double hi) {
  struct Candidate {
    const char* name;
    double lo, hi;
  };
  static const Candidate kTypes[] = {
      {"std::uint8_t", 0, 255},           {"std::int8_t", -128, 127},
      {"std::uint16_t", 0, 65535},        {"std::int16_t", -32768, 32767},
      {"std::uint32_t", 0, 4294967295.0}, {"std::int32_t", -2147483648.0, 2147483647.0},
  };
  for (const Candidate& t : kTypes) {
    if (lo >= t.lo && hi <= t.hi) return t.name;
  }
  return lo >= 0 ? "std::uint64_t" : "std::int64_t";
}

// Physical range of the signal's bits (integers only).
void BitsRange(const Signal& s, double& lo, double& hi) {
  const int bits = static_cast<int>(s.length);
  const double raw_min = s.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
  const double raw_max = s.is_signed ? std::ldexp(1.0, bits - 1) - 1 : std::ldexp(1.0, bits) - 1;
  const double a = raw_min * s.factor + s.offset, b = raw_max * s.factor + s.offset;
  lo = std::min(a, b);
  hi = std::max(a, b);
}

Field MakeField(const Signal& s, std::size_t index) {
  Field f{&s,
          index,
          Snake(Stem(s.name)),
          "k" + Identifier(Stem(s.name)) + "Signal",
          FieldKind::kDouble,
          "double",
          "",
          "",
          {}};
  const bool unit_scale = s.factor == 1.0 && s.offset == 0.0;
  if (s.value_type == ValueType::kFloat32) {
    if (unit_scale) f.kind = FieldKind::kFloat, f.type = "float";
    return f;
  }
  if (s.value_type == ValueType::kFloat64) return f;
  double lo = 0, hi = 0;
  BitsRange(s, lo, hi);
  if (!s.value_labels.empty() && unit_scale) {
    std::set<std::string> names;
    for (const ValueLabel& label : s.value_labels) {
      Enumerator e{"k" + Identifier(label.label), label.raw};
      if (!names.insert(e.name).second) return f;  // two labels, one name: stay numeric
      f.enumerators.push_back(e);
    }
    f.kind = FieldKind::kEnum;
    f.enum_name = Identifier(Stem(s.name));
    f.type = f.enum_name;
    f.underlying = IntType(lo, hi);
    return f;
  }
  if (s.length == 1 && !s.is_signed && unit_scale) {
    f.kind = FieldKind::kBool;
    f.type = "bool";
    return f;
  }
  // An integer member only where it holds the physical value without a second rounding:
  // factor 1 (a factor of 10 would quantise twice, once to the member and once to raw).
  if (s.factor == 1.0 && Integral(s.offset) && std::abs(lo) < 9e15 && std::abs(hi) < 9e15) {
    f.kind = FieldKind::kInt;
    f.type = IntType(lo, hi);
  }
  return f;
}

}  // namespace

std::vector<Chunk> Chunks(const Signal& signal) {
  std::vector<Chunk> chunks;
  std::uint32_t remaining = signal.length;
  if (signal.byte_order == ByteOrder::kLittleEndian) {
    std::uint32_t bit = signal.start_bit, shift = 0;
    while (remaining > 0) {
      const std::uint32_t low = bit % 8;
      const std::uint32_t take = std::min(8 - low, remaining);
      chunks.push_back({bit / 8, low, take, shift});
      shift += take;
      bit += take;
      remaining -= take;
    }
  } else {
    // Motorola: from the MSB at the start bit down through the following bytes.
    std::uint32_t byte = signal.start_bit / 8, high = signal.start_bit % 8;
    while (remaining > 0) {
      const std::uint32_t take = std::min(high + 1, remaining);
      chunks.push_back({byte, high + 1 - take, take, remaining - take});
      remaining -= take;
      ++byte;
      high = 7;
    }
  }
  return chunks;
}

Expected<std::vector<MessageModel>> BuildModel(const Database& db) {
  std::vector<MessageModel> models;
  std::set<std::string> types;
  for (const Message& message : db.messages()) {
    if (message.independent_signals) continue;
    MessageModel model{&message, Identifier(message.name), {}};
    model.type.erase(std::remove(model.type.begin(), model.type.end(), '_'), model.type.end());
    if (!types.insert(model.type).second) {
      return Error{Where(message) + ": message " + message.name + " gives the type name " +
                   model.type + " a second time"};
    }
    std::set<std::string> members;
    for (std::size_t i = 0; i < message.signals.size(); ++i) {
      Field f = MakeField(message.signals[i], i);
      if (!members.insert(f.member).second) {
        return Error{Where(message, message.signals[i]) + ": signal " + message.signals[i].name +
                     " gives the member name " + f.member + " a second time"};
      }
      model.fields.push_back(std::move(f));
    }
    models.push_back(std::move(model));
  }
  return models;
}

}  // namespace activedoor::can::codegen
