// The field words of `activedoor topic pub`, applied to a sample of an IDL topic type. No DDS
// here: the words only become typed values (msg::SetField), checked against the IDL.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/runtime/topic_type.h"

namespace activedoor::tools {

// Sets the fields `words` name, in order, on `sample` (of `type`). A word is either a YAML
// flow mapping, '{door: front_left, mode: ACTUATOR_MODE_TORQUE, torque: [1.5]}', nested maps
// and lists allowed, or one `path=value` pair, 'torque[0]=1.5', 'header.door=front_left',
// 'torque=[1.5, 2]'. A top-level `door` is short for `header.door` (every topic type's key).
// Paths are those of `topic echo`; see msg::SetField for the value rules. A list sets the
// sequence's length as well as its elements.
//
// On a bad word, returns an error of one line naming the field, the value and why, and leaves
// `sample` as it was:
//   field 'torque[8]' = '1': index 8 is beyond the IDL bound 8 (0..7)
// `set` collects the path of every field set (the header's stamp_ns and sequence_number are
// filled per sample unless set).
runtime::Status ApplyFields(const runtime::TopicType& type, void* sample,
                            const std::vector<std::string>& words, std::set<std::string>* set);

}  // namespace activedoor::tools
