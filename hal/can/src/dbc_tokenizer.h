// Tokens of a DBC file (internal to the parser).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "activedoor/can/status.h"

namespace activedoor::can::dbc {

enum class TokenKind { kIdentifier, kNumber, kString, kPunct, kEnd };

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  // as written (strings without quotes and escapes: see `value`)
  std::string value;      // kString: the unescaped contents
  int line = 0;
  int column = 0;  // 1-based
};

// Splits `text` into tokens; the last is kEnd. An unterminated string is an error; a stray
// character outside a string is skipped with a warning (an error if `strict`).
Expected<std::vector<Token>> Tokenize(std::string_view text, std::string_view file, bool strict,
                                      std::vector<std::string>& warnings);

// How a token reads in "got '...'" messages.
std::string Describe(const Token& token);

}  // namespace activedoor::can::dbc
