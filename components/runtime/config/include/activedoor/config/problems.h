// The problems found in one configuration file, each in the one format of every reader:
//
//   file:line: key: value: why
//
// `key` is the dotted path of the field (components.swing.parameters.amplitude, user[2].at),
// `value` what the file holds there (shortened when long), `why` the rule it breaks. Readers
// collect all problems of a file and report them at once, one a line, so that a user fixes a
// file in one go.
#pragma once

#include <string>
#include <vector>

#include "activedoor/runtime/result.h"

namespace activedoor::config {

// Values longer than this are shown as their first kShownValueLength - 3 characters and "...";
// line breaks are shown as "\n", so that a problem stays on one line.
constexpr std::size_t kShownValueLength = 40;
std::string Shorten(const std::string& value);

class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}

  void Add(int line, const std::string& key, const std::string& value, const std::string& why);
  bool ok() const { return lines_.empty(); }
  // Every problem, one a line; Ok when there is none.
  runtime::Status status() const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

}  // namespace activedoor::config
