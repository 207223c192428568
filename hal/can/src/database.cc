#include "activedoor/can/database.h"

#include <utility>

#include "bit_layout.h"

namespace activedoor::can {
namespace {

std::uint64_t Key(std::uint32_t id, bool extended) {
  return (static_cast<std::uint64_t>(extended) << 32) | id;
}

}  // namespace

const ValueLabel* Signal::FindLabel(std::int64_t raw) const {
  for (const ValueLabel& label : value_labels) {
    if (label.raw == raw) return &label;
  }
  return nullptr;
}

std::optional<std::size_t> Message::SignalIndex(std::string_view signal_name) const {
  for (std::size_t i = 0; i < signals.size(); ++i) {
    if (signals[i].name == signal_name) return i;
  }
  return std::nullopt;
}

const Signal* Message::FindSignal(std::string_view signal_name) const {
  const std::optional<std::size_t> i = SignalIndex(signal_name);
  return i ? &signals[*i] : nullptr;
}

const Attribute* Message::FindAttribute(std::string_view attribute_name) const {
  for (const Attribute& a : attributes) {
    if (a.name == attribute_name) return &a;
  }
  return nullptr;
}

Database::Database(std::string file, std::string version, std::vector<Node> nodes,
                   std::vector<Message> messages, std::vector<Attribute> attributes,
                   std::vector<std::string> warnings)
    : file_(std::move(file)),
      version_(std::move(version)),
      nodes_(std::move(nodes)),
      messages_(std::move(messages)),
      attributes_(std::move(attributes)),
      warnings_(std::move(warnings)) {
  for (std::size_t i = 0; i < messages_.size(); ++i) {
    if (messages_[i].independent_signals) continue;
    by_id_.emplace(Key(messages_[i].id, messages_[i].extended), i);
  }
}

const Message* Database::FindMessage(std::uint32_t id, bool extended) const {
  auto it = by_id_.find(Key(id, extended));
  return it == by_id_.end() ? nullptr : &messages_[it->second];
}

const Message* Database::FindMessage(std::string_view name) const {
  for (const Message& m : messages_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

const Attribute* Database::FindAttribute(std::string_view name) const {
  for (const Attribute& a : attributes_) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string Where(const Message& message) {
  return message.file + ":" + std::to_string(message.line);
}

std::string Where(const Message& message, const Signal& signal) {
  return message.file + ":" + std::to_string(signal.line);
}

bool SignalFits(const Signal& signal, std::uint32_t size) {
  return detail::SignalFits(signal, size);
}

std::optional<std::int64_t> AttributeInt(const Attribute* attribute) {
  if (attribute == nullptr) return std::nullopt;
  if (const auto* i = std::get_if<std::int64_t>(&attribute->value)) return *i;
  if (const auto* d = std::get_if<double>(&attribute->value)) {
    if (*d > -9.2e18 && *d < 9.2e18 && *d == static_cast<double>(static_cast<std::int64_t>(*d))) {
      return static_cast<std::int64_t>(*d);
    }
  }
  return std::nullopt;
}

}  // namespace activedoor::can
