// Type-erased description of one IDL topic type, so that bindings and tools can handle samples
// without knowing the C++ type at compile time. One instance per topic type is generated from
// idl/ (see cmake/idl_introspection.py); nothing here is written by hand per message.
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace activedoor::runtime {

struct TopicType {
  std::string_view name;  // DDS type name, e.g. "activedoor::msg::SensorFrame"
  void* (*create)();      // new default-constructed sample
  void (*destroy)(void* sample);
  void (*copy)(const void* from, void* to);
  bool (*equal)(const void* a, const void* b);
  // Writes the sample as indented YAML-like text ("field: value" lines, units from the IDL).
  void (*print)(std::ostream& out, const void* sample, int indent);
  // Whether every sequence and string is within its IDL bound; if not, `violation` names the
  // field ("joint_angle: 9 elements, bound 8"). C++ containers do not enforce IDL bounds, and
  // a peer drops a sample that breaks one, so writers check before sending.
  bool (*within_bounds)(const void* sample, std::string* violation);
  // The door the sample is keyed to (`header.door`), so a binding can keep doors apart.
  std::string_view (*door)(const void* sample);
};

// The description of T; specialised by the generated code for every topic type (a struct whose
// first member is the keyed `SampleHeader header`).
template <class T>
const TopicType& TopicTypeOf();

// Every generated topic type, in IDL order.
std::span<const TopicType* const> AllTopicTypes();

// The topic type with that DDS name, or nullptr.
const TopicType* FindTopicType(std::string_view name);

}  // namespace activedoor::runtime
