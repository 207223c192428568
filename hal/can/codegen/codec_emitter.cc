#include "codec_emitter.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "activedoor/can/frame.h"

namespace activedoor::can::codegen {
namespace {

constexpr const char* kCan = "::activedoor::can::";

// A double literal that reads back to exactly the same value.
std::string Lit(double v) {
  char text[64];
  if (std::isfinite(v) && std::floor(v) == v && std::abs(v) < 1e15) {
    std::snprintf(text, sizeof text, "%.1f", v);
  } else {
    std::snprintf(text, sizeof text, "%a", v);
  }
  return text;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Mask(std::uint32_t bits) {
  return bits >= 64 ? "~std::uint64_t{0}" : "0x" + [&] {
    char t[32];
    std::snprintf(t, sizeof t, "%llx",
                  static_cast<unsigned long long>((std::uint64_t{1} << bits) - 1));
    return std::string(t);
  }() + "u";
}

// The raw value of `s` out of payload `d`.
std::string Extract(const Signal& s) {
  std::string expr;
  for (const Chunk& c : Chunks(s)) {
    if (!expr.empty()) expr += " | ";
    std::string part = "std::uint64_t{d[" + std::to_string(c.byte) + "]}";
    if (c.low != 0) part = "(" + part + " >> " + std::to_string(c.low) + ")";
    if (c.low + c.bits < 8) part = "(" + part + " & " + Mask(c.bits) + ")";
    if (c.shift != 0) part = "(" + part + " << " + std::to_string(c.shift) + ")";
    expr += part;
  }
  return expr;
}

std::string Insert(const Signal& s, const std::string& indent) {
  std::string code;
  for (const Chunk& c : Chunks(s)) {
    std::string part = "raw";
    if (c.shift != 0) part = "(raw >> " + std::to_string(c.shift) + ")";
    part = "(" + part + " & " + Mask(c.bits) + ")";
    if (c.low != 0) part = "(" + part + " << " + std::to_string(c.low) + ")";
    code +=
        indent + "d[" + std::to_string(c.byte) + "] |= static_cast<std::uint8_t>(" + part + ");\n";
  }
  return code;
}

const char* OrderName(ByteOrder o) {
  return o == ByteOrder::kLittleEndian ? "ByteOrder::kLittleEndian" : "ByteOrder::kBigEndian";
}
const char* TypeName(ValueType t) {
  switch (t) {
    case ValueType::kInteger:
      return "ValueType::kInteger";
    case ValueType::kFloat32:
      return "ValueType::kFloat32";
    case ValueType::kFloat64:
      return "ValueType::kFloat64";
  }
  return "?";
}
const char* MuxName(MuxRole r) {
  switch (r) {
    case MuxRole::kPlain:
      return "MuxRole::kPlain";
    case MuxRole::kMultiplexor:
      return "MuxRole::kMultiplexor";
    case MuxRole::kMultiplexed:
      return "MuxRole::kMultiplexed";
  }
  return "?";
}

std::string DbcText(const Signal& s) {
  std::ostringstream o;
  o << s.name << " " << s.start_bit << "|" << s.length << "@"
    << (s.byte_order == ByteOrder::kLittleEndian ? 1 : 0) << (s.is_signed ? "-" : "+") << " ("
    << s.factor << "," << s.offset << ") [" << s.minimum << "|" << s.maximum << "]";
  if (!s.unit.empty()) o << " \"" << s.unit << "\"";
  if (s.mux_role == MuxRole::kMultiplexor) o << ", multiplexor";
  if (s.mux_role == MuxRole::kMultiplexed) o << ", when multiplexor = " << s.mux_value;
  if (s.value_type == ValueType::kFloat32) o << ", IEEE float";
  if (s.value_type == ValueType::kFloat64) o << ", IEEE double";
  return o.str();
}

// The member as a double, as the generic codec sees the physical value.
std::string AsDouble(const Field& f, const std::string& object) {
  const std::string m = object + "." + f.member;
  switch (f.kind) {
    case FieldKind::kBool:
      return "(" + m + " ? 1.0 : 0.0)";
    case FieldKind::kEnum:
      return "static_cast<double>(static_cast<std::int64_t>(" + m + "))";
    case FieldKind::kInt:
    case FieldKind::kFloat:
      return "static_cast<double>(" + m + ")";
    case FieldKind::kDouble:
      return m;
  }
  return m;
}

std::string FromDouble(const Field& f, const std::string& type, const std::string& value) {
  switch (f.kind) {
    case FieldKind::kBool:
      return value + " != 0.0";
    case FieldKind::kEnum:
      return "static_cast<" + type + "::" + f.enum_name + ">(static_cast<std::int64_t>(" + value +
             "))";
    case FieldKind::kInt:
    case FieldKind::kFloat:
      return "static_cast<" + f.type + ">(" + value + ")";
    case FieldKind::kDouble:
      return value;
  }
  return value;
}

bool Active(const Message& m, const Signal& s) {
  return s.mux_role != MuxRole::kMultiplexed || m.multiplexor.has_value();
}

// The mux values some multiplexed signal uses.
std::vector<std::uint32_t> MuxValues(const Message& m) {
  std::vector<std::uint32_t> values;
  for (const Signal& s : m.signals) {
    if (s.mux_role == MuxRole::kMultiplexed &&
        std::find(values.begin(), values.end(), s.mux_value) == values.end()) {
      values.push_back(s.mux_value);
    }
  }
  return values;
}

std::string AnyOf(const std::string& var, const std::vector<std::int64_t>& values) {
  std::string expr;
  for (std::int64_t v : values) {
    if (!expr.empty()) expr += " || ";
    expr += var + " == " + std::to_string(v) + (var == "mux" || var == "value_u" ? "u" : "");
  }
  return expr.empty() ? "false" : expr;
}

void RawRange(const Signal& s, double& lo, double& hi) {
  const int bits = static_cast<int>(s.length);
  lo = s.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
  hi = s.is_signed ? std::ldexp(1.0, bits - 1) - 1 : std::ldexp(1.0, bits) - 1;
}

void EmitUnpackSignal(std::ostringstream& o, const MessageModel& model, const Field& f,
                      const std::string& indent) {
  const Signal& s = *f.signal;
  const std::string fail =
      indent + "  return {CodecStatus::kOutOfRange, " + std::to_string(f.index) + "};\n";
  o << indent << "{  // " << s.name << "\n";
  o << indent << "  const std::uint64_t raw = " << Extract(s) << ";\n";
  if (s.value_type != ValueType::kInteger) {
    if (s.value_type == ValueType::kFloat32) {
      o << indent
        << "  const float number = std::bit_cast<float>(static_cast<std::uint32_t>(raw));\n";
    } else {
      o << indent << "  const double number = std::bit_cast<double>(raw);\n";
    }
    o << indent << "  if (!std::isfinite(number)) "
      << "\n"
      << fail;
    o << indent << "  const double physical = static_cast<double>(number) * " << Lit(s.factor)
      << " + " << Lit(s.offset) << ";\n";
    o << indent << "  if (physical < " << Lit(s.minimum) << " || physical > " << Lit(s.maximum)
      << ")\n"
      << fail;
    o << indent << "  out." << f.member << " = "
      << (f.kind == FieldKind::kFloat ? "number" : "physical") << ";\n";
    o << indent << "}\n";
    return;
  }
  const int bits = static_cast<int>(s.length);
  if (s.is_signed) {
    if (bits < 64) {
      o << indent << "  const std::int64_t value = static_cast<std::int64_t>(raw << " << 64 - bits
        << ") >> " << 64 - bits << ";\n";
    } else {
      o << indent << "  const std::int64_t value = static_cast<std::int64_t>(raw);\n";
    }
  } else {
    o << indent << "  const std::uint64_t value = raw;\n";
  }
  // Decode's range check with half a raw step of slack; left out where the bits cannot
  // exceed it (the scaling is monotonic, so the two ends decide).
  const double slack = std::abs(s.factor) * 0.5;
  const double lo = s.minimum - slack, hi = s.maximum + slack;
  double raw_lo = 0, raw_hi = 0;
  RawRange(s, raw_lo, raw_hi);
  const double a = raw_lo * s.factor + s.offset, b = raw_hi * s.factor + s.offset;
  const bool check = !(std::min(a, b) >= lo && std::max(a, b) <= hi);
  if (check || f.kind == FieldKind::kDouble) {
    o << indent << "  const double physical = static_cast<double>(value) * " << Lit(s.factor)
      << " + " << Lit(s.offset) << ";\n";
  }
  if (check) {
    o << indent << "  if (physical < " << Lit(lo) << " || physical > " << Lit(hi) << ")\n" << fail;
  }
  if (!s.value_labels.empty()) {
    std::vector<std::int64_t> raws;
    bool contiguous = !s.is_signed;
    for (std::size_t k = 0; k < s.value_labels.size(); ++k) {
      raws.push_back(s.value_labels[k].raw);
    }
    std::sort(raws.begin(), raws.end());
    for (std::size_t k = 0; k < raws.size(); ++k)
      contiguous = contiguous && raws[k] == std::int64_t(k);
    if (contiguous) {
      o << indent << "  if (value > " << raws.size() - 1 << "u)  // VAL_ names 0.."
        << raws.size() - 1 << "\n"
        << fail;
    } else {
      o << indent << "  if (!(" << AnyOf("value", raws) << "))  // VAL_\n" << fail;
    }
  }
  o << indent << "  out." << f.member << " = ";
  switch (f.kind) {
    case FieldKind::kBool:
      o << "value != 0";
      break;
    case FieldKind::kEnum:
      o << "static_cast<" << model.type << "::" << f.enum_name << ">(value)";
      break;
    case FieldKind::kInt:
      if (s.factor == 1.0 && s.offset == 0.0) {
        o << "static_cast<" << f.type << ">(value)";
      } else {
        o << "static_cast<" << f.type << ">(static_cast<std::int64_t>(value) * "
          << static_cast<long long>(s.factor) << "LL + " << static_cast<long long>(s.offset)
          << "LL)";
      }
      break;
    case FieldKind::kDouble:
      o << "physical";
      break;
    case FieldKind::kFloat:
      o << "?";  // not reached: floats took the branch above
      break;
  }
  o << ";\n" << indent << "}\n";
}

void EmitPackSignal(std::ostringstream& o, const Field& f, const std::string& indent, bool is_mux) {
  const Signal& s = *f.signal;
  const std::string idx = std::to_string(f.index);
  o << indent << "{  // " << s.name << "\n";
  o << indent << "  const double value = " << AsDouble(f, "in") << ";\n";
  o << indent << "  if (!std::isfinite(value) || value < " << Lit(s.minimum) << " || value > "
    << Lit(s.maximum) << ")\n"
    << indent << "    return {CodecStatus::kOutOfRange, " << idx << ", value};\n";
  o << indent << "  const double scaled = (value - " << Lit(s.offset) << ") / " << Lit(s.factor)
    << ";\n";
  switch (s.value_type) {
    case ValueType::kInteger: {
      const int bits = static_cast<int>(s.length);
      const double low = s.is_signed ? -std::ldexp(1.0, bits - 1) : 0.0;
      const double high = s.is_signed ? std::ldexp(1.0, bits - 1) : std::ldexp(1.0, bits);
      o << indent << "  const double rounded = std::nearbyint(scaled);\n";
      o << indent << "  if (!(rounded >= " << Lit(low) << " && rounded < " << Lit(high) << "))\n"
        << indent << "    return {CodecStatus::kRawOverflow, " << idx << ", value};\n";
      o << indent << "  const std::uint64_t raw = "
        << (s.is_signed ? "static_cast<std::uint64_t>(static_cast<std::int64_t>(rounded))"
                        : "static_cast<std::uint64_t>(rounded)")
        << ";\n";
      break;
    }
    case ValueType::kFloat32:
      // A double beyond the float range has no float: converting it would be undefined.
      o << indent << "  if (!(std::fabs(scaled) <= " << Lit(FLT_MAX) << "))\n"
        << indent << "    return {CodecStatus::kRawOverflow, " << idx << ", value};\n";
      o << indent
        << "  const std::uint64_t raw = "
           "std::bit_cast<std::uint32_t>(static_cast<float>(scaled));\n";
      break;
    case ValueType::kFloat64:
      o << indent << "  const std::uint64_t raw = std::bit_cast<std::uint64_t>(scaled);\n";
      break;
  }
  o << Insert(s, indent + "  ");
  if (is_mux) o << indent << "  mux = raw & " << Mask(s.length) << ";\n";
  o << indent << "}\n";
}

std::string Banner(const EmitOptions& options, const char* what) {
  return "// " + std::string(what) + ", generated by dbc_codegen from " + options.source_name +
         ".\n// Do not edit: the build writes this file again whenever the DBC or the generator "
         "changes.\n";
}

void OpenNamespace(std::ostringstream& o, const std::string& ns) {
  o << "namespace " << ns << " {\n\n";
}
void CloseNamespace(std::ostringstream& o, const std::string& ns) {
  o << "}  // namespace " << ns << "\n";
}

}  // namespace

std::string EmitHeader(const std::vector<MessageModel>& models, const EmitOptions& options) {
  std::ostringstream o;
  o << Banner(options, "Typed codecs of the messages")
    << "// One struct per message with physical values; Unpack checks what can::Decode checks,\n"
       "// Pack what can::Encode checks (activedoor/can/generated_codec.h).\n"
       "#pragma once\n\n#include <cstdint>\n\n#include \"activedoor/can/frame.h\"\n"
       "#include \"activedoor/can/generated_codec.h\"\n\n";
  OpenNamespace(o, options.name_space);
  for (const MessageModel& model : models) {
    const Message& m = *model.message;
    o << "// " << m.name << ": " << FormatId(m.id, m.extended) << ", " << int(m.size) << " bytes"
      << (m.fd ? " CAN FD" : "") << " (" << Where(m) << ").\n";
    o << "struct " << model.type << " {\n";
    o << "  static constexpr const char* kName = " << Quote(m.name) << ";\n";
    o << "  static constexpr std::uint32_t kId = " << m.id << "u;\n";
    o << "  static constexpr bool kExtended = " << (m.extended ? "true" : "false") << ";\n";
    o << "  static constexpr bool kFd = " << (m.fd ? "true" : "false") << ";\n";
    o << "  static constexpr std::uint8_t kSize = " << int(m.size) << ";\n";
    o << "  // The layout this struct was generated from, for can::CheckLayout.\n";
    o << "  static const " << kCan << "MessageLayout& layout();\n";
    o << "  // Index of each signal in the DBC's order (CodecResult::signal).\n";
    for (const Field& f : model.fields) {
      o << "  static constexpr std::int16_t " << f.constant << " = " << f.index << ";\n";
    }
    o << "\n";
    for (const Field& f : model.fields) {
      if (f.kind != FieldKind::kEnum) continue;
      o << "  enum class " << f.enum_name << " : " << f.underlying << " {";
      for (std::size_t k = 0; k < f.enumerators.size(); ++k) {
        o << (k ? ", " : " ") << f.enumerators[k].name << " = " << f.enumerators[k].raw;
      }
      o << " };\n";
    }
    for (const Field& f : model.fields) {
      const char* init = f.kind == FieldKind::kBool   ? "false"
                         : f.kind == FieldKind::kEnum ? ""
                                                      : "0";
      o << "  " << f.type << " " << f.member << "{" << init << "};  // " << DbcText(*f.signal)
        << "\n";
    }
    o << "};\n";
    o << kCan << "CodecResult Unpack(const " << kCan << "Frame& frame, " << model.type
      << "& out);\n";
    o << kCan << "CodecResult Pack(const " << model.type << "& in, " << kCan
      << "Frame& frame);\n\n";
  }
  CloseNamespace(o, options.name_space);
  return o.str();
}

std::string EmitSource(const std::vector<MessageModel>& models, const EmitOptions& options) {
  std::ostringstream o;
  o << Banner(options, "Typed codecs of the messages") << "#include \"" << options.header_include
    << "\"\n\n#include <bit>\n#include <cmath>\n\n";
  OpenNamespace(o, options.name_space);
  o << "using " << kCan << "ByteOrder;\nusing " << kCan << "CodecStatus;\nusing " << kCan
    << "MuxRole;\nusing " << kCan << "ValueType;\n\n";
  o << "namespace {\n\n";
  for (const MessageModel& model : models) {
    for (const Field& f : model.fields) {
      if (f.signal->value_labels.empty()) continue;
      o << "constexpr " << kCan << "ValueLabelLayout k" << model.type << "Labels" << f.index
        << "[] = {";
      for (const ValueLabel& l : f.signal->value_labels) {
        o << "{" << l.raw << ", " << Quote(l.label) << "}, ";
      }
      o << "};\n";
    }
    o << "constexpr " << kCan << "SignalLayout k" << model.type << "Signals[] = {\n";
    for (const Field& f : model.fields) {
      const Signal& s = *f.signal;
      o << "    {" << Quote(s.name) << ", " << s.start_bit << ", " << s.length << ", "
        << OrderName(s.byte_order) << ", " << (s.is_signed ? "true" : "false") << ", "
        << TypeName(s.value_type) << ", " << Lit(s.factor) << ", " << Lit(s.offset) << ", "
        << Lit(s.minimum) << ", " << Lit(s.maximum) << ", " << MuxName(s.mux_role) << ", "
        << s.mux_value << ", ";
      if (s.value_labels.empty()) {
        o << "{}";
      } else {
        o << "k" << model.type << "Labels" << f.index;
      }
      o << "},\n";
    }
    o << "};\n\n";
  }
  o << "}  // namespace\n\n";

  for (const MessageModel& model : models) {
    const Message& m = *model.message;
    const std::string source = options.source_name + ":" + std::to_string(m.line);
    o << "const " << kCan << "MessageLayout& " << model.type << "::layout() {\n"
      << "  static constexpr " << kCan << "MessageLayout kLayout{" << Quote(m.name) << ", " << m.id
      << "u, " << (m.extended ? "true" : "false") << ", " << (m.fd ? "true" : "false") << ", "
      << int(m.size) << ", k" << model.type << "Signals, " << Quote(source) << "};\n"
      << "  return kLayout;\n}\n\n";

    const std::optional<std::size_t> mux_index = m.multiplexor;
    // Unpack
    o << kCan << "CodecResult Unpack(const " << kCan << "Frame& frame, " << model.type
      << "& out) {\n";
    o << "  if (frame.id != " << m.id
      << "u || frame.extended != " << (m.extended ? "true" : "false")
      << ") return {CodecStatus::kWrongId};\n";
    o << "  if (frame.fd != " << (m.fd ? "true" : "false")
      << ") return {CodecStatus::kWrongFormat};\n";
    o << "  if (frame.size != " << int(m.size) << ") return {CodecStatus::kWrongSize};\n";
    o << "  const std::uint8_t* d = frame.data.data();\n";
    if (mux_index) {
      const Signal& mux = m.signals[*mux_index];
      o << "  const std::uint64_t mux = " << Extract(mux) << ";\n";
      if (mux.value_labels.empty()) {
        std::vector<std::int64_t> used;
        for (std::uint32_t v : MuxValues(m)) used.push_back(v);
        o << "  if (!(" << AnyOf("mux", used) << ")) return {CodecStatus::kNoMultiplexed, "
          << *mux_index << "};\n";
      }
    }
    for (const Field& f : model.fields) {
      const Signal& s = *f.signal;
      if (!Active(m, s)) continue;
      if (s.mux_role == MuxRole::kMultiplexed) {
        o << "  if (mux == " << s.mux_value << "u) ";
        EmitUnpackSignal(o, model, f, "  ");
      } else {
        EmitUnpackSignal(o, model, f, "  ");
      }
    }
    o << "  return {};\n}\n\n";

    // Pack
    o << kCan << "CodecResult Pack(const " << model.type << "& in, " << kCan << "Frame& frame) {\n";
    o << "  frame = " << kCan << "Frame{};\n";
    o << "  frame.id = " << m.id << "u;\n  frame.extended = " << (m.extended ? "true" : "false")
      << ";\n  frame.fd = " << (m.fd ? "true" : "false")
      << ";\n  frame.bitrate_switch = " << (m.bitrate_switch ? "true" : "false")
      << ";\n  frame.size = " << int(m.size) << ";\n";
    o << "  std::uint8_t* d = frame.data.data();\n";
    if (mux_index) {
      o << "  std::uint64_t mux = 0;\n";
      EmitPackSignal(o, model.fields[*mux_index], "  ", true);
    }
    for (const Field& f : model.fields) {
      const Signal& s = *f.signal;
      if (s.mux_role == MuxRole::kMultiplexor || !Active(m, s)) continue;
      if (s.mux_role == MuxRole::kMultiplexed) {
        o << "  if (mux == " << s.mux_value << "u) ";
        EmitPackSignal(o, f, "  ", false);
      } else {
        EmitPackSignal(o, f, "  ", false);
      }
    }
    o << "  return {};\n}\n\n";
  }
  CloseNamespace(o, options.name_space);
  return o.str();
}

std::string EmitTestingHeader(const std::vector<MessageModel>&, const EmitOptions& options) {
  std::ostringstream o;
  o << Banner(options, "The generated codecs in the generic codec's terms (tests only)")
    << "// Every message's Pack/Unpack with one double per signal in DBC order, as can::Encode\n"
       "// and can::Decode take them, so a test can hold both codecs side by side.\n"
       "#pragma once\n\n#include <cstdint>\n#include <span>\n\n#include \""
    << options.header_include << "\"\n\n";
  OpenNamespace(o, options.name_space + "::testing");
  o << "using MessageCodec = " << kCan
    << "GeneratedMessage;\n\n"
       "// Every message of the database, in DBC order.\n"
       "std::span<const MessageCodec> Messages();\n\n";
  CloseNamespace(o, options.name_space + "::testing");
  return o.str();
}

std::string EmitTestingSource(const std::vector<MessageModel>& models, const EmitOptions& options) {
  std::ostringstream o;
  o << Banner(options, "The generated codecs in the generic codec's terms (tests only)")
    << "#include \"" << options.testing_include << "\"\n\n#include <cmath>\n#include <limits>\n\n";
  OpenNamespace(o, options.name_space + "::testing");
  o << "namespace {\n\n";
  for (const MessageModel& model : models) {
    const Message& m = *model.message;
    o << kCan << "CodecResult Unpack" << model.type << "(const " << kCan
      << "Frame& frame, std::span<double> values, std::span<std::uint8_t> present) {\n";
    o << "  " << model.type << " m;\n  const " << kCan
      << "CodecResult result = Unpack(frame, m);\n  if (!result) return result;\n";
    o << "  for (double& v : values) v = 0.0;\n  for (std::uint8_t& p : present) p = 0;\n";
    if (m.multiplexor) {
      o << "  const auto mux = static_cast<std::uint64_t>("
        << AsDouble(model.fields[*m.multiplexor], "m") << ");\n";
    }
    for (const Field& f : model.fields) {
      const Signal& s = *f.signal;
      if (!Active(m, s)) continue;
      const std::string body = "values[" + std::to_string(f.index) + "] = " + AsDouble(f, "m") +
                               ", present[" + std::to_string(f.index) + "] = 1;\n";
      if (s.mux_role == MuxRole::kMultiplexed) {
        o << "  if (mux == " << s.mux_value << "u) " << body;
      } else {
        o << "  " << body;
      }
    }
    o << "  return result;\n}\n\n";
    o << kCan << "CodecResult Pack" << model.type << "(std::span<const double> values, " << kCan
      << "Frame& frame) {\n  " << model.type << " m;\n";
    for (const Field& f : model.fields) {
      const std::string v = "values[" + std::to_string(f.index) + "]";
      // A value the member cannot hold is out of the DBC range too (which lies inside the
      // signal's bits, and those inside the member's type): rejected as Encode rejects it.
      const std::string reject = " return {" + std::string(kCan) + "CodecStatus::kOutOfRange, " +
                                 std::to_string(f.index) + ", " + v + "};\n";
      if (f.kind == FieldKind::kBool) {
        o << "  if (!(" << v << " == 0.0 || " << v << " == 1.0))" << reject;
      } else if (f.kind == FieldKind::kInt || f.kind == FieldKind::kEnum) {
        const std::string t = f.kind == FieldKind::kInt ? f.type : f.underlying;
        o << "  if (!(" << v << " >= static_cast<double>(std::numeric_limits<" << t
          << ">::lowest()) && " << v << " < static_cast<double>(std::numeric_limits<" << t
          << ">::max()) + 1.0 && std::trunc(" << v << ") == " << v << "))" << reject;
      }
      o << "  m." << f.member << " = " << FromDouble(f, model.type, v) << ";\n";
    }
    o << "  return Pack(m, frame);\n}\n\n";
  }
  o << "constexpr MessageCodec kMessages[] = {\n";
  for (const MessageModel& model : models) {
    o << "    {" << Quote(model.message->name) << ", &" << model.type << "::layout, &Unpack"
      << model.type << ", &Pack" << model.type << "},\n";
  }
  o << "};\n\n}  // namespace\n\nstd::span<const MessageCodec> Messages() { return kMessages; "
       "}\n\n";
  CloseNamespace(o, options.name_space + "::testing");
  return o.str();
}

}  // namespace activedoor::can::codegen
