#include "activedoor/hal/reject_log.h"

#include <cstdio>

namespace activedoor::hal {

std::string RejectLog::Line(const std::string& key, Entry& entry, std::int64_t now_ns) const {
  std::string line = key + ": " + entry.last_detail;
  if (entry.unlogged > 1) {
    char text[96];
    std::snprintf(text, sizeof text, " (%llu frames rejected for this cause in the last %.1f s)",
                  static_cast<unsigned long long>(entry.unlogged),
                  static_cast<double>(now_ns - entry.logged_ns) * 1e-9);
    line += text;
  }
  entry.logged_ns = now_ns;
  entry.unlogged = 0;
  return line;
}

std::optional<std::string> RejectLog::Note(const std::string& key, const std::string& detail,
                                           std::int64_t now_ns) {
  auto [it, fresh] = entries_.try_emplace(key);
  Entry& entry = it->second;
  ++entry.total;
  ++entry.unlogged;
  entry.last_detail = detail;
  if (fresh) {
    entry.logged_ns = now_ns;
    entry.unlogged = 0;
    return key + ": " + detail;
  }
  if (now_ns - entry.logged_ns < interval_ns_) return std::nullopt;
  return Line(key, entry, now_ns);
}

std::vector<std::string> RejectLog::Flush(std::int64_t now_ns) {
  std::vector<std::string> lines;
  for (auto& [key, entry] : entries_) {
    if (entry.unlogged == 0 || now_ns - entry.logged_ns < interval_ns_) continue;
    lines.push_back(Line(key, entry, now_ns));
  }
  return lines;
}

std::uint64_t RejectLog::total(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? 0 : it->second.total;
}

}  // namespace activedoor::hal
