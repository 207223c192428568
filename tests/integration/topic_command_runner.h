// `activedoor topic ...` run in the test's process, with its exit code and output captured.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "topic_command.h"

namespace activedoor::testing {

struct CommandResult {
  int code;
  std::string out, err;
};

inline CommandResult Topic(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = tools::TopicCommand(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace activedoor::testing
