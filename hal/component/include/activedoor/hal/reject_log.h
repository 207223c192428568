// Log lines for rejected frames, rate-limited per cause. A sender that keeps sending bad frames
// (1 kHz on the door bus) must not write a line per frame: per key (message and cause) the
// first rejection is logged at once, later ones at most once per interval, each line carrying
// how many frames were rejected for that key since the previous line. Time is passed in.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace activedoor::hal {

class RejectLog {
 public:
  explicit RejectLog(std::int64_t interval_ns = 1'000'000'000) : interval_ns_(interval_ns) {}

  // One rejected frame at `now_ns`: the line to log now, or nullopt (counted for a later line).
  std::optional<std::string> Note(const std::string& key, const std::string& detail,
                                  std::int64_t now_ns);

  // Lines for the keys whose interval has elapsed with rejections not yet logged; call once
  // per cycle so a count is not held back when the bad frames stop.
  std::vector<std::string> Flush(std::int64_t now_ns);

  // Rejections counted for `key` since it was first seen.
  std::uint64_t total(const std::string& key) const;

 private:
  struct Entry {
    std::int64_t logged_ns = 0;
    std::uint64_t unlogged = 0;  // rejections since the last line
    std::uint64_t total = 0;
    std::string last_detail;
  };
  std::string Line(const std::string& key, Entry& entry, std::int64_t now_ns) const;

  std::int64_t interval_ns_;
  std::map<std::string, Entry> entries_;
};

}  // namespace activedoor::hal
