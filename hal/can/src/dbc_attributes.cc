// BA_DEF_, BA_DEF_DEF_, BA_.
#include <algorithm>
#include <cmath>

#include "dbc_parser_impl.h"

namespace activedoor::can::dbc {
namespace {

const char* ObjectKeyword(ObjectType object) {
  switch (object) {
    case ObjectType::kNetwork:
      return "the network";
    case ObjectType::kNode:
      return "BU_";
    case ObjectType::kMessage:
      return "BO_";
    case ObjectType::kSignal:
      return "SG_";
    case ObjectType::kEnvironment:
      return "EV_";
  }
  return "?";
}

bool ParseObjectKeyword(std::string_view text, ObjectType& object) {
  if (text == "BU_")
    object = ObjectType::kNode;
  else if (text == "BO_")
    object = ObjectType::kMessage;
  else if (text == "SG_")
    object = ObjectType::kSignal;
  else if (text == "EV_")
    object = ObjectType::kEnvironment;
  else
    return false;
  return true;
}

void SetAttribute(std::vector<Attribute>& attributes, std::string name, AttributeValue value) {
  for (Attribute& a : attributes) {
    if (a.name == name) {
      a.value = std::move(value);
      return;
    }
  }
  attributes.push_back({std::move(name), std::move(value)});
}

}  // namespace

const AttributeDefinition* Parser::FindDefinition(std::string_view name) const {
  for (const AttributeDefinition& d : definitions_) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

bool Parser::ParseAttributeDefinition() {
  const Token& keyword = Next();
  AttributeDefinition definition;
  definition.line = keyword.line;
  if (Peek().kind == TokenKind::kIdentifier) {
    if (!ParseObjectKeyword(Peek().text, definition.object)) {
      return FailExpected("BU_, BO_, SG_, EV_ or a quoted attribute name after BA_DEF_", Peek());
    }
    Next();
  }
  if (!ExpectString("a quoted attribute name", definition.name)) return false;
  subject_ = "BA_DEF_ \"" + definition.name + "\"";
  if (FindDefinition(definition.name) != nullptr) {
    if (!Problem(definition.line, subject_, "attribute defined twice (the first one is kept)")) {
      return false;
    }
    return SkipRestOfStatement();
  }
  const Token& type = Peek();
  if (type.kind != TokenKind::kIdentifier) {
    return FailExpected("an attribute type (INT, HEX, FLOAT, STRING, ENUM)", type);
  }
  Next();
  if (type.text == "INT" || type.text == "HEX" || type.text == "FLOAT") {
    definition.type = type.text == "INT"   ? AttributeType::kInt
                      : type.text == "HEX" ? AttributeType::kHex
                                           : AttributeType::kFloat;
    if (!ExpectNumber("a minimum", definition.minimum)) return false;
    if (!ExpectNumber("a maximum", definition.maximum)) return false;
  } else if (type.text == "STRING") {
    definition.type = AttributeType::kString;
  } else if (type.text == "ENUM") {
    definition.type = AttributeType::kEnum;
    while (Peek().kind == TokenKind::kString) {
      definition.labels.push_back(Next().value);
      if (!IsPunct(Peek(), ',')) break;
      Next();
    }
    if (definition.labels.empty()) return FailExpected("a quoted enumeration label", Peek());
  } else {
    return FailExpected("an attribute type (INT, HEX, FLOAT, STRING, ENUM)", type);
  }
  if (!ExpectStatementEnd()) return false;
  definitions_.push_back(std::move(definition));
  return true;
}

bool Parser::ParseAttributeValue(const AttributeDefinition& definition, AttributeValue& out) {
  const Token& token = Peek();
  const std::string context = "a value for attribute '" + definition.name + "'";
  switch (definition.type) {
    case AttributeType::kInt:
    case AttributeType::kHex: {
      double value = 0;
      if (!ExpectNumber(context + " (integer)", value)) return false;
      if (value != std::floor(value) || std::abs(value) > 9.2e18) {
        return FailExpected(context + " (integer)", token);
      }
      const bool ranged = definition.minimum != 0 || definition.maximum != 0;
      if (ranged && (value < definition.minimum || value > definition.maximum)) {
        // Kept as written: tools treat the BA_DEF_ range as a hint.
        if (!Problem(token.line, subject_,
                     "value " + std::string(token.text) + " is outside the BA_DEF_ range [" +
                         std::to_string(static_cast<long long>(definition.minimum)) + ", " +
                         std::to_string(static_cast<long long>(definition.maximum)) + "]")) {
          return false;
        }
      }
      out = static_cast<std::int64_t>(value);
      return true;
    }
    case AttributeType::kFloat: {
      double value = 0;
      if (!ExpectNumber(context + " (number)", value)) return false;
      out = value;
      return true;
    }
    case AttributeType::kString: {
      std::string value;
      if (!ExpectString(context + " (quoted string)", value)) return false;
      out = std::move(value);
      return true;
    }
    case AttributeType::kEnum: {
      if (token.kind == TokenKind::kString) {
        auto it = std::find(definition.labels.begin(), definition.labels.end(), token.value);
        if (it == definition.labels.end()) {
          if (!Problem(token.line, subject_,
                       "'" + token.value + "' is not a label of the enumeration (kept)")) {
            return false;
          }
        }
        out = token.value;
        Next();
        return true;
      }
      std::int64_t index = 0;
      if (!ExpectInteger(context + " (enumeration index)", 0,
                         static_cast<std::int64_t>(definition.labels.size()) - 1, index)) {
        return false;
      }
      out = definition.labels[static_cast<std::size_t>(index)];
      return true;
    }
  }
  return false;
}

bool Parser::ParseAttributeDefault() {
  Next();
  const Token& name_token = Peek();
  std::string name;
  if (!ExpectString("a quoted attribute name after BA_DEF_DEF_", name)) return false;
  subject_ = "BA_DEF_DEF_ \"" + name + "\"";
  const AttributeDefinition* found = FindDefinition(name);
  if (found == nullptr) {
    if (!Problem(name_token.line, subject_, "no BA_DEF_ defines the attribute (ignored)")) {
      return false;
    }
    return SkipRestOfStatement();
  }
  AttributeDefinition& definition =
      definitions_[static_cast<std::size_t>(found - definitions_.data())];
  AttributeValue value;
  if (!ParseAttributeValue(definition, value)) return false;
  definition.default_value = std::move(value);
  return ExpectStatementEnd();
}

bool Parser::ParseAttribute() {
  Next();
  const Token& name_token = Peek();
  std::string name;
  if (!ExpectString("a quoted attribute name after BA_", name)) return false;
  subject_ = "BA_ \"" + name + "\"";
  const AttributeDefinition* definition = FindDefinition(name);
  if (definition == nullptr) {
    if (!Problem(name_token.line, subject_, "no BA_DEF_ defines the attribute (ignored)")) {
      return false;
    }
    return SkipRestOfStatement();
  }
  ObjectType object = ObjectType::kNetwork;
  const Token& object_token = Peek();
  if (object_token.kind == TokenKind::kIdentifier &&
      ParseObjectKeyword(object_token.text, object)) {
    Next();
  }
  if (object != definition->object) {
    if (!Problem(object_token.line, subject_,
                 std::string("defined for ") + ObjectKeyword(definition->object) + " but set on " +
                     ObjectKeyword(object) + " (ignored)")) {
      return false;
    }
    return SkipRestOfStatement();
  }
  std::vector<Attribute>* target = &network_attributes_;
  std::vector<Attribute> ignored;
  switch (object) {
    case ObjectType::kNetwork:
      break;
    case ObjectType::kNode: {
      Node* node = nullptr;
      if (!ParseNodeRef("BA_ BU_", node)) return false;
      if (node == nullptr) return SkipRestOfStatement();
      target = &ignored;  // node attributes are not used
      break;
    }
    case ObjectType::kMessage: {
      Message* message = nullptr;
      if (!ParseMessageRef("BA_ BO_", message)) return false;
      if (message == nullptr) return SkipRestOfStatement();
      target = &message->attributes;
      break;
    }
    case ObjectType::kSignal: {
      Message* message = nullptr;
      Signal* signal = nullptr;
      if (!ParseSignalRef("BA_ SG_", message, signal)) return false;
      if (signal == nullptr) return SkipRestOfStatement();
      target = &signal->attributes;
      break;
    }
    case ObjectType::kEnvironment: {
      std::string variable;
      if (!ExpectName("an environment variable name in BA_ EV_", variable)) return false;
      target = &ignored;
      break;
    }
  }
  AttributeValue value;
  if (!ParseAttributeValue(*definition, value)) return false;
  SetAttribute(*target, name, std::move(value));
  return ExpectStatementEnd();
}

}  // namespace activedoor::can::dbc
