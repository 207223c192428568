#include "activedoor/config/problems.h"

namespace activedoor::config {

std::string Shorten(const std::string& value) {
  std::string one_line;
  for (char c : value) {
    if (c == '\n') {
      one_line += "\\n";
    } else if (c != '\r') {
      one_line += c;
    }
  }
  if (one_line.size() <= kShownValueLength) return one_line;
  return one_line.substr(0, kShownValueLength - 3) + "...";
}

void Problems::Add(int line, const std::string& key, const std::string& value,
                   const std::string& why) {
  lines_.push_back(file_ + ":" + std::to_string(line) + ": " + key + ": " + Shorten(value) + ": " +
                   why);
}

runtime::Status Problems::status() const {
  if (lines_.empty()) return runtime::Status::Ok();
  std::string all;
  for (const std::string& line : lines_) all += (all.empty() ? "" : "\n") + line;
  return runtime::Error{all};
}

}  // namespace activedoor::config
