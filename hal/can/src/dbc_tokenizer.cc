#include "dbc_tokenizer.h"

#include <cctype>
#include <cstdio>
#include <string>

namespace activedoor::can::dbc {
namespace {

bool IsIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

constexpr std::string_view kPunct = ":;|@()[],+-";

}  // namespace

Expected<std::vector<Token>> Tokenize(std::string_view text, std::string_view file, bool strict,
                                      std::vector<std::string>& warnings) {
  std::vector<Token> tokens;
  tokens.reserve(text.size() / 6 + 16);
  int line = 1;
  std::size_t line_start = 0;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto where = [&](int at_line) {
    return std::string(file) + ":" + std::to_string(at_line) + ": ";
  };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    Token token;
    token.line = line;
    token.column = static_cast<int>(i - line_start) + 1;
    const std::size_t begin = i;
    if (c == '"') {
      token.kind = TokenKind::kString;
      ++i;
      bool closed = false;
      while (i < n) {
        const char s = text[i];
        if (s == '"') {
          closed = true;
          ++i;
          break;
        }
        if (s == '\\' && i + 1 < n) {
          token.value += text[i + 1];
          if (text[i + 1] == '\n') {
            ++line;
            line_start = i + 2;
          }
          i += 2;
          continue;
        }
        if (s == '\n') {
          ++line;
          line_start = i + 1;
        }
        token.value += s;
        ++i;
      }
      if (!closed) {
        return Error{where(token.line) + "string: unterminated (expected a closing '\"')"};
      }
      token.text = text.substr(begin, i - begin);
    } else if (IsIdentStart(c)) {
      token.kind = TokenKind::kIdentifier;
      while (i < n && IsIdentChar(text[i])) ++i;
      token.text = text.substr(begin, i - begin);
    } else if (IsDigit(c) || ((c == '-' || c == '+' || c == '.') && i + 1 < n &&
                              (IsDigit(text[i + 1]) || text[i + 1] == '.'))) {
      token.kind = TokenKind::kNumber;
      if (c == '-' || c == '+') ++i;
      while (i < n && (IsDigit(text[i]) || text[i] == '.')) ++i;
      if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < n && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < n && IsDigit(text[j])) {
          i = j;
          while (i < n && IsDigit(text[i])) ++i;
        }
      }
      // "1abc" is not a number followed by an identifier: keep it together for the message.
      while (i < n && IsIdentChar(text[i])) ++i;
      token.text = text.substr(begin, i - begin);
    } else if (kPunct.find(c) != std::string_view::npos) {
      token.kind = TokenKind::kPunct;
      ++i;
      token.text = text.substr(begin, 1);
    } else {
      char shown[16];
      if (std::isprint(static_cast<unsigned char>(c))) {
        std::snprintf(shown, sizeof shown, "'%c'", c);
      } else {
        std::snprintf(shown, sizeof shown, "0x%02X", static_cast<unsigned char>(c));
      }
      std::string message = where(line) + "character " + shown + ": not DBC outside a string";
      if (strict) return Error{std::move(message)};
      // Bytes of another encoding or a stray character: one warning per line is enough.
      if (warnings.empty() || warnings.back().rfind(where(line), 0) != 0) {
        warnings.push_back(std::move(message) + "; skipped");
      }
      ++i;
      continue;
    }
    tokens.push_back(std::move(token));
  }
  Token end;
  end.kind = TokenKind::kEnd;
  end.line = line;
  end.column = static_cast<int>(i - line_start) + 1;
  tokens.push_back(std::move(end));
  return tokens;
}

std::string Describe(const Token& token) {
  if (token.kind == TokenKind::kEnd) return "end of file";
  std::string text(token.text.substr(0, 40));
  if (token.text.size() > 40) text += "...";
  return "'" + text + "'";
}

}  // namespace activedoor::can::dbc
