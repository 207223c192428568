// The signal database: messages (frames) and their signals, as read from a DBC file.
// Immutable once parsed; the HAL and the simulated ECUs share one instance per file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

namespace activedoor::can {

enum class ByteOrder {
  kLittleEndian,  // Intel, DBC "@1": start bit is the LSB, bits ascend
  kBigEndian,     // Motorola, DBC "@0": start bit is the MSB (sawtooth numbering)
};

enum class ValueType { kInteger, kFloat32, kFloat64 };  // SIG_VALTYPE_ 0/1/2

enum class MuxRole {
  kPlain,        // always present
  kMultiplexor,  // "M": its raw value selects the multiplexed signals
  kMultiplexed,  // "mN": present when the multiplexor's raw value is N
};

// A BA_ value: INT/HEX as integer, FLOAT as double, STRING and ENUM (its label) as text.
using AttributeValue = std::variant<std::int64_t, double, std::string>;

struct Attribute {
  std::string name;
  AttributeValue value;
};

struct ValueLabel {
  std::int64_t raw = 0;
  std::string label;
};

struct Signal {
  std::string name;
  std::uint32_t start_bit = 0;  // as written in the DBC
  std::uint32_t length = 0;     // bits, 1..64
  ByteOrder byte_order = ByteOrder::kLittleEndian;
  bool is_signed = false;
  ValueType value_type = ValueType::kInteger;
  double factor = 1.0;  // physical = raw * factor + offset
  double offset = 0.0;
  double minimum = 0.0;  // physical range; DBC [0|0] is replaced by the raw range
  double maximum = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  MuxRole mux_role = MuxRole::kPlain;
  std::uint32_t mux_value = 0;  // for kMultiplexed
  std::string comment;
  std::vector<ValueLabel> value_labels;  // VAL_: the raw values an enumeration may take
  std::vector<Attribute> attributes;
  int line = 0;  // line of the SG_ in the file

  const ValueLabel* FindLabel(std::int64_t raw) const;
};

struct Message {
  std::uint32_t id = 0;  // without the DBC extended-id flag
  bool extended = false;
  std::string name;
  std::uint8_t size = 0;  // payload bytes
  std::string transmitter;
  std::vector<Signal> signals;
  std::string comment;
  std::vector<Attribute> attributes;
  std::string file;  // the DBC it came from, for messages ("hal/door.dbc")
  // VECTOR__INDEPENDENT_SIG_MSG: Vector's holder of signals placed in no frame. Listed in
  // messages() but never found by id and never on a bus.
  bool independent_signals = false;
  int line = 0;  // line of the BO_ in the file

  // Derived from attributes after parsing.
  bool fd = false;                            // VFrameFormat StandardCAN_FD / ExtendedCAN_FD
  bool bitrate_switch = false;                // CANFD_BRS
  std::optional<std::int64_t> cycle_time_ms;  // GenMsgCycleTime > 0
  std::optional<std::uint16_t> e2e_data_id;   // E2EDataId: frame is E2E-protected
  std::optional<std::size_t> multiplexor;     // index of the "M" signal

  std::optional<std::size_t> SignalIndex(std::string_view signal_name) const;
  const Signal* FindSignal(std::string_view signal_name) const;
  const Attribute* FindAttribute(std::string_view attribute_name) const;
};

struct Node {
  std::string name;
  std::string comment;
};

class Database {
 public:
  Database() = default;
  Database(std::string file, std::string version, std::vector<Node> nodes,
           std::vector<Message> messages, std::vector<Attribute> attributes,
           std::vector<std::string> warnings);

  const std::string& file() const { return file_; }
  const std::string& version() const { return version_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Message>& messages() const { return messages_; }
  // Network attributes (BA_ without object), e.g. Baudrate, BaudrateCANFD.
  const std::vector<Attribute>& attributes() const { return attributes_; }
  // What the tolerant parser skipped or found inconsistent, "file:line: what: why" (empty
  // after a strict load).
  const std::vector<std::string>& warnings() const { return warnings_; }

  const Message* FindMessage(std::uint32_t id, bool extended) const;
  const Message* FindMessage(std::string_view name) const;
  const Attribute* FindAttribute(std::string_view name) const;

 private:
  std::string file_;
  std::string version_;
  std::vector<Node> nodes_;
  std::vector<Message> messages_;
  std::vector<Attribute> attributes_;
  std::vector<std::string> warnings_;
  std::unordered_map<std::uint64_t, std::size_t> by_id_;
};

// "hal/door.dbc:57": where a message or signal is defined, for error messages.
std::string Where(const Message& message);
std::string Where(const Message& message, const Signal& signal);

// True if the signal's bits lie inside a payload of `size` bytes (a tolerant load keeps
// signals that do not fit their message; the codec refuses them).
bool SignalFits(const Signal& signal, std::uint32_t size);

// Integer view of an attribute value (INT/HEX, or a FLOAT with an integral value).
std::optional<std::int64_t> AttributeInt(const Attribute* attribute);

}  // namespace activedoor::can
