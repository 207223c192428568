#include "topic_discovery_rules.h"

#include <fnmatch.h>

#include <algorithm>

namespace activedoor::tools {

DiscoverySettling::State DiscoverySettling::At(Duration elapsed,
                                               std::optional<Duration> last_change) const {
  if (last_change && elapsed >= minimum && elapsed - *last_change >= quiet) return State::kSettled;
  return elapsed >= maximum ? State::kTimedOut : State::kWatching;
}

DiscoverySettling::Duration DiscoverySettling::NextCheck(
    Duration elapsed, std::optional<Duration> last_change) const {
  if (At(elapsed, last_change) != State::kWatching) return Duration{0};
  Duration until = maximum;
  if (last_change) until = std::min(until, std::max(minimum, *last_change + quiet));
  return std::max(until - elapsed, Duration{1});
}

namespace {

bool NamesMatch(const std::string& a, const std::string& b) {
  return fnmatch(a.c_str(), b.c_str(), 0) == 0 || fnmatch(b.c_str(), a.c_str(), 0) == 0;
}

}  // namespace

bool PartitionsMatch(const std::vector<std::string>& writer,
                     const std::vector<std::string>& reader) {
  // Fast DDS takes an empty list as the default partition only literally: it matches a list
  // that holds "", not a pattern that would match "" ("*").
  const auto has_default = [](const std::vector<std::string>& list) {
    return std::find(list.begin(), list.end(), std::string()) != list.end();
  };
  if (writer.empty() || reader.empty()) {
    return writer.empty() ? reader.empty() || has_default(reader) : has_default(writer);
  }
  return std::any_of(writer.begin(), writer.end(), [&](const std::string& a) {
    return std::any_of(reader.begin(), reader.end(),
                       [&](const std::string& b) { return NamesMatch(a, b); });
  });
}

std::string PartitionsText(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return "(default)";
  std::string text;
  for (const std::string& p : partitions) text += (text.empty() ? "'" : ", '") + p + "'";
  return text;
}

}  // namespace activedoor::tools
