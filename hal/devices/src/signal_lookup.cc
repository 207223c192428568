#include "signal_lookup.h"

#include "activedoor/can/codec.h"

namespace activedoor::devices::detail {

can::Expected<const can::Message*> FindMessage(const can::Database& db, const std::string& name) {
  const can::Message* message = db.FindMessage(name);
  if (message == nullptr) {
    return can::Error{db.file() + ": no message '" + name + "' in the signal database"};
  }
  return message;
}

can::Expected<std::size_t> FindSignal(const can::Message& message, const std::string& name) {
  auto index = message.SignalIndex(name);
  if (!index) {
    return can::Error{can::Where(message) + ": message " + message.name + " has no signal '" +
                      name + "'"};
  }
  return *index;
}

can::Expected<const can::Message*> FindProtectedMessage(const can::Database& db,
                                                        const std::string& name) {
  auto message = FindMessage(db, name);
  if (!message) return message;
  if (!(*message)->e2e_data_id) {
    return can::Error{can::Where(**message) + ": message " + name +
                      " is not E2E-protected (no E2EDataId)"};
  }
  if (auto layout = can::ValidateE2eLayout(**message); !layout) {
    return can::Error{layout.message()};
  }
  return message;
}

can::Status ResolveSignals(const can::Message& message,
                           std::initializer_list<std::pair<const char*, std::size_t*>> signals) {
  for (const auto& [name, index] : signals) {
    auto found = FindSignal(message, name);
    if (!found) return can::Error{found.message()};
    *index = *found;
  }
  return {};
}

can::Status CheckValueTable(const can::Message& message, std::size_t index,
                            std::span<const char* const> labels) {
  const can::Signal& signal = message.signals[index];
  for (std::size_t raw = 0; raw < labels.size(); ++raw) {
    const can::ValueLabel* label = signal.FindLabel(static_cast<std::int64_t>(raw));
    if (label == nullptr || label->label != labels[raw]) {
      return can::Error{can::Where(message, signal) + ": " + signal.name + " value " +
                        std::to_string(raw) + " is " +
                        (label ? "'" + label->label + "'" : std::string("missing")) +
                        ", expected '" + labels[raw] + "'"};
    }
  }
  if (signal.value_labels.size() != labels.size()) {
    return can::Error{can::Where(message, signal) + ": " + signal.name + " has " +
                      std::to_string(signal.value_labels.size()) + " values, expected " +
                      std::to_string(labels.size())};
  }
  return {};
}

can::Expected<can::Frame> EncodeProtected(const can::Message& message,
                                          const std::vector<double>& values,
                                          can::E2eProtector& protector) {
  auto frame = can::Encode(message, values);
  if (!frame) return frame;
  if (auto s = protector.Protect(*frame); !s) return can::Error{s.message()};
  return frame;
}

}  // namespace activedoor::devices::detail
