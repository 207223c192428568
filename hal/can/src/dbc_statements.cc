// VERSION, NS_, BS_, BU_, BO_, SG_, CM_, VAL_, SIG_VALTYPE_.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dbc_parser_impl.h"

namespace activedoor::can::dbc {
namespace {

constexpr std::uint32_t kExtendedFlag = 0x80000000u;
constexpr std::string_view kIndependentSignals = "VECTOR__INDEPENDENT_SIG_MSG";

// Keywords that end the NS_ symbol list (they are statements, never new symbols).
constexpr std::string_view kAfterNewSymbols[] = {"BS_", "BU_", "BO_", "SG_", "VERSION", "NS_"};

bool IsDigits(std::string_view text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

bool Parser::ParseVersion() {
  Next();
  return ExpectString("a quoted version after VERSION", version_);
}

bool Parser::ParseNewSymbols() {
  Next();
  if (!ExpectPunct(':', "after NS_")) return false;
  // The symbol list: keywords such as CM_ or BA_DEF_, on as many lines as it takes, up to the
  // next statement. A keyword followed by anything but another symbol is that statement.
  while (Peek().kind == TokenKind::kIdentifier) {
    const std::string_view word = Peek().text;
    if (std::find(std::begin(kAfterNewSymbols), std::end(kAfterNewSymbols), word) !=
        std::end(kAfterNewSymbols)) {
      break;
    }
    if (Peek(1).kind != TokenKind::kIdentifier && Peek(1).kind != TokenKind::kEnd) break;
    Next();
  }
  return true;
}

bool Parser::ParseBitTiming() {
  const int line = Next().line;
  if (!ExpectPunct(':', "after BS_")) return false;
  while (OnSameLine(Peek(), line) && !StartsStatement()) Next();  // baudrate:BTR1,BTR2
  return true;
}

bool Parser::ParseNodes() {
  const int line = Next().line;
  if (!ExpectPunct(':', "after BU_")) return false;
  // Long node lists run over several lines: a following line continues the list when it holds
  // nothing but names (an unknown statement such as "FOO_ 1 2;" does not).
  int list_line = line;
  while (IsName(Peek()) && !IsStatementKeyword(Peek().text)) {
    if (Peek().line != list_line) {
      const int next_line = Peek().line;
      for (std::size_t i = 0; OnSameLine(Peek(i), next_line); ++i) {
        if (!IsName(Peek(i)) || IsStatementKeyword(Peek(i).text)) return true;
      }
      list_line = next_line;
    }
    const int at = Peek().line;
    Node node;
    if (!ExpectName("a node name in BU_", node.name)) return false;
    if (std::any_of(nodes_.begin(), nodes_.end(), [&](auto& n) { return n.name == node.name; })) {
      if (!Problem(at, "BU_", "node '" + node.name + "' listed twice (kept once)")) return false;
      continue;
    }
    nodes_.push_back(std::move(node));
  }
  return true;
}

bool Parser::ParseMessage() {
  const Token& keyword = Next();
  Message message;
  message.file = file_;
  message.line = keyword.line;
  std::int64_t id = 0;
  if (!ExpectInteger("message id after BO_", 0, std::numeric_limits<std::uint32_t>::max(), id)) {
    return false;
  }
  if (!ExpectName("a message name after the id", message.name)) return false;
  subject_ = "BO_ " + message.name;
  if (!ExpectPunct(':', "after the message name")) return false;
  std::int64_t size = 0;
  if (!ExpectInteger("message size in bytes", 0, 64, size)) return false;
  if (OnSameLine(Peek(), message.line) && IsName(Peek()) && !StartsStatement()) {
    if (!ExpectName("the transmitting node after the message size", message.transmitter)) {
      return false;
    }
  } else {
    if (!Problem(message.line, "message " + message.name,
                 "no transmitting node after the size (Vector__XXX assumed)")) {
      return false;
    }
    message.transmitter = "Vector__XXX";
  }
  // Vector's container for signals not placed in any frame: kept, but never on a bus.
  message.independent_signals = message.name == kIndependentSignals;
  const auto raw_id = static_cast<std::uint32_t>(id);
  message.extended = (raw_id & kExtendedFlag) != 0;
  message.id = raw_id & ~kExtendedFlag;
  message.size = static_cast<std::uint8_t>(size);
  messages_.push_back(std::move(message));
  in_message_ = true;
  return true;
}

bool Parser::ParseMultiplexIndicator(Signal& signal) {
  const Token& mux = Next();
  const std::string_view text = mux.text;
  const std::string what = subject_;
  if (text == "M") {
    signal.mux_role = MuxRole::kMultiplexor;
    return true;
  }
  if (text.size() >= 2 && text[0] == 'm' && text.size() <= 11) {
    const bool nested = text.back() == 'M';
    const std::string_view digits = text.substr(1, text.size() - (nested ? 2 : 1));
    if (IsDigits(digits) && digits.size() <= 9) {
      signal.mux_role = MuxRole::kMultiplexed;
      signal.mux_value = static_cast<std::uint32_t>(std::stoul(std::string(digits)));
      if (nested) {
        // Extended multiplexing (SG_MUL_VAL_): the signal is present with m<value> of the
        // message's multiplexor; what it selects in turn is not decoded.
        return Problem(mux.line, what,
                       "extended multiplexing ('" + std::string(text) +
                           "') is not decoded; the signal is read as m" + std::string(digits));
      }
      return true;
    }
  }
  return FailExpected("':' or a multiplexer indicator ('M' or 'm<value>') after the signal name",
                      mux);
}

bool Parser::ParseSignal() {
  const Token& keyword = Next();
  if (!in_message_ || messages_.empty()) {
    return Fail(keyword.line, "must follow its BO_ (signal outside a message)");
  }
  Message& message = messages_.back();
  Signal signal;
  signal.line = keyword.line;
  if (!ExpectName("a signal name after SG_", signal.name)) return false;
  subject_ = "SG_ " + message.name + "." + signal.name;
  if (IsName(Peek()) && !IsPunct(Peek(), ':')) {
    if (!ParseMultiplexIndicator(signal)) return false;
  }
  if (!ExpectPunct(':', "after the signal name")) return false;
  std::int64_t start = 0, length = 0;
  if (!ExpectInteger("start bit", 0, 511, start)) return false;
  if (!ExpectPunct('|', "between start bit and length")) return false;
  if (!ExpectInteger("signal length in bits", 1, 64, length)) return false;
  signal.start_bit = static_cast<std::uint32_t>(start);
  signal.length = static_cast<std::uint32_t>(length);
  if (!ParseByteOrderAndSign(signal)) return false;
  if (!ExpectPunct('(', "before factor,offset")) return false;
  if (!ExpectNumber("a factor", signal.factor)) return false;
  if (!ExpectPunct(',', "between factor and offset")) return false;
  if (!ExpectNumber("an offset", signal.offset)) return false;
  if (!ExpectPunct(')', "after factor,offset")) return false;
  if (!ExpectPunct('[', "before minimum|maximum")) return false;
  if (!ExpectNumber("a minimum", signal.minimum)) return false;
  if (!ExpectPunct('|', "between minimum and maximum")) return false;
  if (!ExpectNumber("a maximum", signal.maximum)) return false;
  if (!ExpectPunct(']', "after minimum|maximum")) return false;
  if (!ExpectString("a quoted unit", signal.unit)) return false;
  if (!ParseReceivers(signal)) return false;
  if (std::any_of(message.signals.begin(), message.signals.end(),
                  [&](auto& s) { return s.name == signal.name; })) {
    // Kept: decoding shows both; lookups by name find the first.
    if (!Problem(signal.line, "signal " + message.name + "." + signal.name,
                 "defined twice in the message")) {
      return false;
    }
  }
  message.signals.push_back(std::move(signal));
  return true;
}

bool Parser::ParseReceivers(Signal& signal) {
  const int line = Previous().line;  // receivers end with the line
  while (OnSameLine(Peek(), line) && IsName(Peek()) && !StartsStatement()) {
    std::string receiver;
    if (!ExpectName("a receiving node (or Vector__XXX) after the unit", receiver)) return false;
    signal.receivers.push_back(std::move(receiver));
    if (IsPunct(Peek(), ',') && OnSameLine(Peek(), line)) Next();
  }
  if (OnSameLine(Peek(), line)) {
    return FailExpected("a receiving node (or Vector__XXX) after the unit", Peek());
  }
  if (signal.receivers.empty()) {
    if (!Problem(line, subject_, "no receiving node after the unit (Vector__XXX assumed)")) {
      return false;
    }
    signal.receivers.push_back("Vector__XXX");
  }
  return true;
}

bool Parser::ParseByteOrderAndSign(Signal& signal) {
  const Token& at = Peek();
  const Token& order = Peek(1);
  const Token& sign = Peek(2);
  const bool ok = IsPunct(at, '@') && order.kind == TokenKind::kNumber &&
                  (order.text == "0" || order.text == "1") &&
                  (IsPunct(sign, '+') || IsPunct(sign, '-'));
  if (!ok) {
    std::string got;
    for (std::size_t i = 0; i < 3 && OnSameLine(Peek(i), at.line); ++i) {
      got += std::string(Peek(i).text);
      if (IsPunct(Peek(i), '(')) break;
    }
    return Fail(at.line,
                "expected '@1+', '@1-', '@0+' or '@0-' (byte order, sign) after signal length, "
                "got " +
                    (got.empty() ? Describe(at) : "'" + got + "'"));
  }
  signal.byte_order = order.text == "1" ? ByteOrder::kLittleEndian : ByteOrder::kBigEndian;
  signal.is_signed = IsPunct(sign, '-');
  Next();
  Next();
  Next();
  return true;
}

bool Parser::ParseMessageRef(std::string_view context, Message*& message) {
  message = nullptr;
  const Token& token = Peek();
  std::int64_t id = 0;
  if (!ExpectInteger("a message id in " + std::string(context), 0,
                     std::numeric_limits<std::uint32_t>::max(), id)) {
    return false;
  }
  const auto raw = static_cast<std::uint32_t>(id);
  for (Message& m : messages_) {
    if (m.id == (raw & ~kExtendedFlag) && m.extended == ((raw & kExtendedFlag) != 0)) {
      message = &m;
      return true;
    }
  }
  return Problem(token.line, std::string(context) + " " + std::string(token.text),
                 "no BO_ defines message id " + std::string(token.text) + " (statement ignored)");
}

bool Parser::ParseSignalRef(std::string_view context, Message*& message, Signal*& signal) {
  signal = nullptr;
  if (!ParseMessageRef(context, message)) return false;
  const Token& token = Peek();
  std::string name;
  if (!ExpectName("a signal name in " + std::string(context), name)) return false;
  if (message == nullptr) return true;
  for (Signal& s : message->signals) {
    if (s.name == name) {
      signal = &s;
      return true;
    }
  }
  return Problem(token.line, std::string(context) + " " + message->name + "." + name,
                 "message " + message->name + " has no signal '" + name + "' (statement ignored)");
}

bool Parser::ParseNodeRef(std::string_view context, Node*& node) {
  node = nullptr;
  const Token& token = Peek();
  std::string name;
  if (!ExpectName("a node name after " + std::string(context), name)) return false;
  auto found = std::find_if(nodes_.begin(), nodes_.end(), [&](auto& n) { return n.name == name; });
  if (found != nodes_.end()) {
    node = &*found;
    return true;
  }
  return Problem(token.line, std::string(context) + " " + name,
                 "BU_ does not list node '" + name + "' (statement ignored)");
}

bool Parser::ParseComment() {
  Next();
  std::string text;
  const Token& object = Peek();
  if (object.kind == TokenKind::kString) {
    Next();  // network comment: not kept
  } else if (object.kind == TokenKind::kIdentifier && object.text == "BU_") {
    Next();
    subject_ = "CM_ BU_";
    Node* node = nullptr;
    if (!ParseNodeRef("CM_ BU_", node)) return false;
    if (node == nullptr) return SkipRestOfStatement();
    if (!ExpectString("a quoted comment", node->comment)) return false;
  } else if (object.kind == TokenKind::kIdentifier && object.text == "BO_") {
    Next();
    subject_ = "CM_ BO_";
    Message* message = nullptr;
    if (!ParseMessageRef("CM_ BO_", message)) return false;
    if (message == nullptr) return SkipRestOfStatement();
    if (!ExpectString("a quoted comment", message->comment)) return false;
  } else if (object.kind == TokenKind::kIdentifier && object.text == "SG_") {
    Next();
    subject_ = "CM_ SG_";
    Message* message = nullptr;
    Signal* signal = nullptr;
    if (!ParseSignalRef("CM_ SG_", message, signal)) return false;
    if (signal == nullptr) return SkipRestOfStatement();
    if (!ExpectString("a quoted comment", signal->comment)) return false;
  } else if (object.kind == TokenKind::kIdentifier && object.text == "EV_") {
    Next();
    if (!ExpectName("an environment variable name after CM_ EV_", text)) return false;
    if (!ExpectString("a quoted comment", text)) return false;
  } else {
    return FailExpected("a quoted comment or BU_/BO_/SG_/EV_ after CM_", object);
  }
  return ExpectStatementEnd();
}

bool Parser::ParseValueDescriptions() {
  Next();
  if (Peek().kind == TokenKind::kIdentifier) return SkipRestOfStatement();  // environment var
  Message* message = nullptr;
  Signal* signal = nullptr;
  if (!ParseSignalRef("VAL_", message, signal)) return false;
  if (signal == nullptr) return SkipRestOfStatement();
  subject_ = "VAL_ " + message->name + "." + signal->name;
  std::vector<ValueLabel> labels;
  while (!IsPunct(Peek(), ';') && !AtEnd() && !StartsStatement()) {
    ValueLabel label;
    double raw = 0;
    const Token& token = Peek();
    if (!ExpectNumber("a raw value (or ';')", raw)) return false;
    // Raw values are integers; some tools write them as 1.0 or beyond 64 bits.
    if (raw != std::floor(raw) || raw < -9.2e18 || raw > 1.8e19) {
      return FailExpected("an integer raw value (or ';')", token);
    }
    label.raw = raw > 9.2e18 ? static_cast<std::int64_t>(static_cast<std::uint64_t>(raw))
                             : static_cast<std::int64_t>(raw);
    if (!ExpectString("a quoted label after the raw value", label.label)) return false;
    labels.push_back(std::move(label));
  }
  signal->value_labels = std::move(labels);
  return ExpectStatementEnd();
}

bool Parser::ParseSignalValueType() {
  Next();
  Message* message = nullptr;
  Signal* signal = nullptr;
  if (!ParseSignalRef("SIG_VALTYPE_", message, signal)) return false;
  if (signal == nullptr) return SkipRestOfStatement();
  subject_ = "SIG_VALTYPE_ " + message->name + "." + signal->name;
  if (IsPunct(Peek(), ':')) Next();  // some tools leave the ':' out
  const Token& token = Peek();
  std::int64_t type = 0;
  if (!ExpectInteger("value type 0 (integer), 1 (float) or 2 (double)", 0, 2, type)) return false;
  const std::uint32_t needed = type == 1 ? 32 : type == 2 ? 64 : signal->length;
  if (signal->length != needed) {
    if (!Problem(token.line, "signal " + message->name + "." + signal->name,
                 std::to_string(signal->length) + " bits cannot hold a " +
                     (type == 1 ? "float" : "double") + " (needs " + std::to_string(needed) +
                     "); read as an integer")) {
      return false;
    }
    return ExpectStatementEnd();
  }
  signal->value_type = type == 1   ? ValueType::kFloat32
                       : type == 2 ? ValueType::kFloat64
                                   : ValueType::kInteger;
  return ExpectStatementEnd();
}

}  // namespace activedoor::can::dbc
