// The DBC parser's internals: a cursor over tokens, one method per statement, and the
// database under construction.
//
// Two kinds of trouble, both reported as "file:line: what: why":
// - A malformed statement (Fail): the statement is dropped, the parser skips to the next
//   statement and goes on; the message becomes a warning ("...; statement skipped").
// - A recoverable inconsistency that Vector tools accept (Problem): a transmitter missing
//   from BU_, a comment for a signal that does not exist, a range wider than the bits...
//   The statement keeps what makes sense and the message becomes a warning.
// In strict mode either is an error and the first one stops the parse. Only a tokenizer error
// (unterminated string) stops a tolerant parse.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/dbc_parser.h"
#include "dbc_tokenizer.h"

namespace activedoor::can::dbc {

enum class ObjectType { kNetwork, kNode, kMessage, kSignal, kEnvironment };
enum class AttributeType { kInt, kHex, kFloat, kString, kEnum };

struct AttributeDefinition {
  std::string name;
  ObjectType object = ObjectType::kNetwork;
  AttributeType type = AttributeType::kInt;
  double minimum = 0;
  double maximum = 0;
  std::vector<std::string> labels;  // kEnum
  std::optional<AttributeValue> default_value;
  int line = 0;
};

// True for the keywords that start a DBC statement (BO_, CM_, VAL_TABLE_, ...).
bool IsStatementKeyword(std::string_view word);

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string_view file, const DbcOptions& options,
         std::vector<std::string> warnings);

  // The whole file. False with error() set on the first problem in strict mode.
  bool Run();
  const std::optional<Error>& error() const { return error_; }
  Database TakeDatabase();

 private:
  // Cursor.
  const Token& Peek(std::size_t ahead = 0) const;
  const Token& Next();
  const Token& Previous() const { return tokens_[position_ == 0 ? 0 : position_ - 1]; }
  bool AtEnd() const { return Peek().kind == TokenKind::kEnd; }
  bool IsPunct(const Token& token, char c) const;
  bool OnSameLine(const Token& token, int line) const {
    return token.kind != TokenKind::kEnd && token.line == line;
  }
  // The token at `position_ + ahead` is the first of its line and a statement keyword.
  bool StartsStatement(std::size_t ahead = 0) const;
  // A name: an identifier, or (with a warning) a word that starts with a digit ("2ndRowHeat").
  bool IsName(const Token& token) const;

  // Errors and expectations ("file:line: <subject_>: expected X, got 'Y'").
  bool Fail(int line, std::string why);
  bool FailExpected(std::string_view what, const Token& got);
  // A recoverable problem: a warning (true) or, in strict mode, the error (false).
  bool Problem(int line, const std::string& what, const std::string& why);
  bool ExpectPunct(char c, std::string_view context);
  bool ExpectName(std::string_view context, std::string& out);
  bool ExpectString(std::string_view context, std::string& out);
  bool ExpectNumber(std::string_view context, double& out);
  bool ExpectInteger(std::string_view context, std::int64_t min, std::int64_t max,
                     std::int64_t& out);
  bool ExpectStatementEnd();
  // After a statement refers to something that does not exist: drop the rest of it.
  bool SkipRestOfStatement();
  // After a malformed statement: on to the next ';' or the next line that starts a statement.
  void Resynchronise();

  // Statements (dbc_statements.cc, dbc_attributes.cc).
  bool ParseVersion();
  bool ParseNewSymbols();
  bool ParseBitTiming();
  bool ParseNodes();
  bool ParseMessage();
  bool ParseSignal();
  bool ParseMultiplexIndicator(Signal& signal);
  bool ParseByteOrderAndSign(Signal& signal);
  bool ParseReceivers(Signal& signal);
  bool ParseComment();
  bool ParseValueDescriptions();
  bool ParseSignalValueType();
  bool ParseAttributeDefinition();
  bool ParseAttributeDefault();
  bool ParseAttribute();
  bool SkipStatement();

  // Lookups for statements that refer to earlier ones. `message`/`signal`/`node` stay null
  // (with a problem recorded) when the object does not exist; false only on a syntax error or
  // a strict-mode problem.
  bool ParseMessageRef(std::string_view context, Message*& message);
  bool ParseSignalRef(std::string_view context, Message*& message, Signal*& signal);
  bool ParseNodeRef(std::string_view context, Node*& node);
  const AttributeDefinition* FindDefinition(std::string_view name) const;
  bool ParseAttributeValue(const AttributeDefinition& definition, AttributeValue& out);

  // After the last statement (dbc_validate.cc).
  bool ApplyDefaultsAndDerive();
  bool DeriveFrameFormat(Message& message);
  bool FindMultiplexor(Message& message);
  bool Validate();
  bool ValidateMessage(const Message& message);
  bool ValidateSignal(const Message& message, const Signal& signal);
  bool ValidateLayout(const Message& message);

  std::string Where(int line) const;

  std::vector<Token> tokens_;
  std::size_t position_ = 0;
  std::string file_;
  DbcOptions options_;
  std::optional<Error> error_;
  std::string subject_;  // what the statement being parsed is about ("SG_ Command.Mode")

  std::string version_;
  std::vector<Node> nodes_;
  std::vector<Message> messages_;
  std::vector<Attribute> network_attributes_;
  std::vector<AttributeDefinition> definitions_;
  std::vector<std::string> warnings_;
  bool in_message_ = false;  // the last statement was BO_ or SG_
};

}  // namespace activedoor::can::dbc
