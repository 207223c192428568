// What the DBC codec generator makes of a database: per message a C++ struct name and per
// signal a member with a C++ type chosen from the DBC (see FieldKind), and the bit chunks
// that move a signal's raw value in and out of the payload.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "activedoor/can/database.h"
#include "activedoor/can/status.h"

namespace activedoor::can::codegen {

enum class FieldKind {
  kBool,    // 1 unsigned bit, factor 1, offset 0
  kEnum,    // integer with VAL_ labels, factor 1, offset 0: a nested enum class
  kInt,     // integer with factor 1 and an integral offset: the smallest integer type for it
  kFloat,   // IEEE float (SIG_VALTYPE_ 1), factor 1, offset 0
  kDouble,  // everything else: physical = raw * factor + offset
};

struct Enumerator {
  std::string name;  // "kTorque"
  std::int64_t raw;
};

struct Field {
  const Signal* signal;
  std::size_t index;     // in message.signals
  std::string member;    // "torque_setpoint"
  std::string constant;  // "kTorqueSetpointSignal": its index as a constant of the struct
  FieldKind kind;
  std::string type;        // C++ type of the member ("double", "std::int16_t", "Mode")
  std::string enum_name;   // kEnum: "Mode"
  std::string underlying;  // kEnum: underlying integer type
  std::vector<Enumerator> enumerators;
};

struct MessageModel {
  const Message* message;
  std::string type;  // "Drive1Command"
  std::vector<Field> fields;
};

// One byte's share of a signal: (payload byte >> low) & mask(bits) is the part of the raw
// value at bit `shift`.
struct Chunk {
  std::uint32_t byte, low, bits, shift;
};
std::vector<Chunk> Chunks(const Signal& signal);

// The model of every message that is on the bus, or an error naming the file:line of what the
// generator cannot express (a member name twice in one message).
Expected<std::vector<MessageModel>> BuildModel(const Database& db);

}  // namespace activedoor::can::codegen
