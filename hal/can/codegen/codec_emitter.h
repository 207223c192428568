// C++ text of the generated codec: a header with one struct per message and Pack/Unpack
// overloads, its source with the bit layout as constants, and a testing adapter that speaks
// the generic codec's language (one double per signal in DBC order).
#pragma once

#include <string>
#include <vector>

#include "codec_model.h"

namespace activedoor::can::codegen {

struct EmitOptions {
  std::string source_name;      // "hal/door.dbc", in comments and layouts
  std::string name_space;       // "activedoor::can::door"
  std::string header_include;   // "activedoor/can/door_codec.h"
  std::string testing_include;  // "activedoor/can/door_codec_testing.h"
};

std::string EmitHeader(const std::vector<MessageModel>& models, const EmitOptions& options);
std::string EmitSource(const std::vector<MessageModel>& models, const EmitOptions& options);
std::string EmitTestingHeader(const std::vector<MessageModel>& models, const EmitOptions& options);
std::string EmitTestingSource(const std::vector<MessageModel>& models, const EmitOptions& options);

}  // namespace activedoor::can::codegen
