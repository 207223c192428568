#include "activedoor/can/dbc_parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dbc_parser_impl.h"

namespace activedoor::can {
namespace dbc {
namespace {

// Legal DBC sections ActiveDoor does not use: read over up to their ';'.
constexpr std::string_view kSkipped[] = {
    "VAL_TABLE_",  "BO_TX_BU_",   "EV_",           "ENVVAR_DATA_",     "SGTYPE_",
    "SGTYPE_VAL_", "SIG_GROUP_",  "SIG_TYPE_REF_", "SIGTYPE_VALTYPE_", "BA_DEF_SGTYPE_",
    "BA_SGTYPE_",  "BA_DEF_REL_", "BA_REL_",       "BA_DEF_DEF_REL_",  "BU_SG_REL_",
    "BU_EV_REL_",  "BU_BO_REL_",  "SG_MUL_VAL_",   "CAT_DEF_",         "CAT_",
    "FILTER",      "EV_DATA_",    "NS_DESC_"};

constexpr std::string_view kParsed[] = {"VERSION", "NS_",     "BS_",         "BU_",
                                        "BO_",     "SG_",     "CM_",         "BA_",
                                        "VAL_",    "BA_DEF_", "BA_DEF_DEF_", "SIG_VALTYPE_"};

bool IsSkipped(std::string_view word) {
  return std::find(std::begin(kSkipped), std::end(kSkipped), word) != std::end(kSkipped);
}

constexpr std::string_view kKeywordList =
    "a DBC keyword (VERSION, BU_, BO_, SG_, CM_, BA_DEF_, BA_, VAL_, ...)";

}  // namespace

bool IsStatementKeyword(std::string_view word) {
  return IsSkipped(word) ||
         std::find(std::begin(kParsed), std::end(kParsed), word) != std::end(kParsed);
}

Parser::Parser(std::vector<Token> tokens, std::string_view file, const DbcOptions& options,
               std::vector<std::string> warnings)
    : tokens_(std::move(tokens)), file_(file), options_(options), warnings_(std::move(warnings)) {}

const Token& Parser::Peek(std::size_t ahead) const {
  const std::size_t i = std::min(position_ + ahead, tokens_.size() - 1);
  return tokens_[i];
}

const Token& Parser::Next() {
  const Token& token = Peek();
  if (position_ < tokens_.size() - 1) ++position_;
  return token;
}

bool Parser::IsPunct(const Token& token, char c) const {
  return token.kind == TokenKind::kPunct && token.text[0] == c;
}

bool Parser::StartsStatement(std::size_t ahead) const {
  const std::size_t i = std::min(position_ + ahead, tokens_.size() - 1);
  const Token& token = tokens_[i];
  if (token.kind != TokenKind::kIdentifier || !IsStatementKeyword(token.text)) return false;
  return i == 0 || tokens_[i - 1].line != token.line;
}

bool Parser::IsName(const Token& token) const {
  if (token.kind == TokenKind::kIdentifier) return true;
  // The tokenizer keeps "2ndRowHeat" together as one (malformed) number.
  return token.kind == TokenKind::kNumber &&
         std::all_of(token.text.begin(), token.text.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
         });
}

std::string Parser::Where(int line) const { return file_ + ":" + std::to_string(line) + ": "; }

bool Parser::Fail(int line, std::string why) {
  if (!error_) error_ = Error{Where(line) + (subject_.empty() ? "" : subject_ + ": ") + why};
  return false;
}

bool Parser::FailExpected(std::string_view what, const Token& got) {
  // At the end of the file, the statement that is cut short is on the last token's line.
  const int line = got.kind == TokenKind::kEnd && position_ > 0 ? Previous().line : got.line;
  return Fail(line, "expected " + std::string(what) + ", got " + Describe(got));
}

bool Parser::Problem(int line, const std::string& what, const std::string& why) {
  std::string message = Where(line) + what + ": " + why;
  if (options_.strict) {
    if (!error_) error_ = Error{std::move(message)};
    return false;
  }
  warnings_.push_back(std::move(message));
  return true;
}

bool Parser::ExpectPunct(char c, std::string_view context) {
  if (!IsPunct(Peek(), c)) {
    return FailExpected("'" + std::string(1, c) + "' " + std::string(context), Peek());
  }
  Next();
  return true;
}

bool Parser::ExpectName(std::string_view context, std::string& out) {
  const Token& token = Peek();
  if (!IsName(token)) return FailExpected(context, token);
  out = std::string(token.text);
  Next();
  if (token.kind != TokenKind::kIdentifier) {
    return Problem(token.line, (subject_.empty() ? std::string(context) : subject_) + " " + out,
                   "the name starts with a digit (not a C identifier)");
  }
  return true;
}

bool Parser::ExpectString(std::string_view context, std::string& out) {
  if (Peek().kind != TokenKind::kString) return FailExpected(context, Peek());
  out = Next().value;
  return true;
}

bool Parser::ExpectNumber(std::string_view context, double& out) {
  const Token& token = Peek();
  if (token.kind == TokenKind::kNumber) {
    std::string_view text = token.text;
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && end == text.data() + text.size() && std::isfinite(value)) {
      out = value;
      Next();
      return true;
    }
  }
  return FailExpected(context, token);
}

bool Parser::ExpectInteger(std::string_view context, std::int64_t min, std::int64_t max,
                           std::int64_t& out) {
  const Token& token = Peek();
  if (token.kind == TokenKind::kNumber) {
    std::string_view text = token.text;
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc() && end == text.data() + text.size()) {
      if (value < min || value > max) {
        return Fail(token.line, std::string(context) + " must be in " + std::to_string(min) + ".." +
                                    std::to_string(max) + ", got " + Describe(token));
      }
      out = value;
      Next();
      return true;
    }
  }
  return FailExpected(context, token);
}

bool Parser::ExpectStatementEnd() {
  if (IsPunct(Peek(), ';')) {
    Next();
    return true;
  }
  // A forgotten ';' before the next statement's line: the statement itself is complete.
  if (AtEnd() || StartsStatement()) {
    return Problem(Previous().line, subject_, "missing ';' at the end of the statement");
  }
  return FailExpected("';' at the end of the statement", Peek());
}

bool Parser::SkipRestOfStatement() {
  while (!AtEnd() && !IsPunct(Peek(), ';') && !StartsStatement()) Next();
  if (IsPunct(Peek(), ';')) Next();
  return true;
}

void Parser::Resynchronise() {
  while (!AtEnd() && !StartsStatement()) {
    if (IsPunct(Next(), ';')) return;
  }
}

bool Parser::SkipStatement() {
  const Token& keyword = Next();
  const int line = keyword.line;
  while (!AtEnd() && !IsPunct(Peek(), ';')) {
    if (StartsStatement()) return Problem(line, subject_, "missing ';' at the end");
    Next();
  }
  if (AtEnd()) return Problem(line, subject_, "missing ';' before the end of the file");
  Next();
  return true;
}

bool Parser::Run() {
  while (!AtEnd()) {
    const Token& token = Peek();
    subject_.clear();
    if (token.kind != TokenKind::kIdentifier || !IsStatementKeyword(token.text)) {
      FailExpected(kKeywordList, token);
      if (options_.strict) return false;
      warnings_.push_back(error_->message + "; skipped up to the next statement");
      error_.reset();
      Next();
      Resynchronise();
      in_message_ = false;
      continue;
    }
    const std::string keyword(token.text);
    subject_ = keyword;
    bool ok = false;
    if (keyword == "SG_") {
      ok = ParseSignal();
    } else if (keyword == "VERSION") {
      ok = ParseVersion();
    } else if (keyword == "NS_") {
      ok = ParseNewSymbols();
    } else if (keyword == "BS_") {
      ok = ParseBitTiming();
    } else if (keyword == "BU_") {
      ok = ParseNodes();
    } else if (keyword == "BO_") {
      ok = ParseMessage();
    } else if (keyword == "CM_") {
      ok = ParseComment();
    } else if (keyword == "BA_DEF_") {
      ok = ParseAttributeDefinition();
    } else if (keyword == "BA_DEF_DEF_") {
      ok = ParseAttributeDefault();
    } else if (keyword == "BA_") {
      ok = ParseAttribute();
    } else if (keyword == "VAL_") {
      ok = ParseValueDescriptions();
    } else if (keyword == "SIG_VALTYPE_") {
      ok = ParseSignalValueType();
    } else {
      ok = SkipStatement();
    }
    if (!ok) {
      if (options_.strict || !error_) return false;
      // Malformed: drop the statement, keep the file. SG_ lines after a bad SG_ still belong to
      // their message; after a bad BO_ they have none.
      warnings_.push_back(error_->message + "; statement skipped");
      error_.reset();
      if (keyword == "BO_") in_message_ = false;
      Resynchronise();
      continue;
    }
    if (keyword != "SG_" && keyword != "BO_") in_message_ = false;
  }
  subject_.clear();
  return ApplyDefaultsAndDerive() && Validate();
}

namespace {

int LineOf(const std::string& warning, std::size_t prefix) {
  int line = 0;
  for (std::size_t i = prefix;
       i < warning.size() && warning[i] >= '0' && warning[i] <= '9' && line < 100'000'000; ++i) {
    line = line * 10 + (warning[i] - '0');
  }
  return line;
}

}  // namespace

Database Parser::TakeDatabase() {
  // Parse and validation warnings in file order, as an editor would walk them.
  const std::size_t prefix = file_.size() + 1;
  std::stable_sort(warnings_.begin(), warnings_.end(), [&](const auto& a, const auto& b) {
    return LineOf(a, prefix) < LineOf(b, prefix);
  });
  return Database(file_, std::move(version_), std::move(nodes_), std::move(messages_),
                  std::move(network_attributes_), std::move(warnings_));
}

}  // namespace dbc

Expected<Database> ParseDbc(std::string_view text, std::string_view file_name,
                            const DbcOptions& options) {
  std::vector<std::string> warnings;
  Expected<std::vector<dbc::Token>> tokens =
      dbc::Tokenize(text, file_name, options.strict, warnings);
  if (!tokens) return Error{tokens.message()};
  dbc::Parser parser(std::move(tokens.value()), file_name, options, std::move(warnings));
  if (!parser.Run()) return *parser.error();
  return parser.TakeDatabase();
}

Expected<Database> LoadDbc(const std::string& path, const DbcOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the signal database"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path + ": read error"};
  return ParseDbc(text.str(), path, options);
}

}  // namespace activedoor::can
