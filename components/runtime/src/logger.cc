#include "activedoor/runtime/logger.h"

#include <atomic>
#include <cstdio>

namespace activedoor::runtime {
namespace {
std::atomic<Logger::Level> min_level{Logger::Level::kInfo};

const char* LevelName(Logger::Level level) {
  switch (level) {
    case Logger::Level::kDebug: return "debug";
    case Logger::Level::kInfo: return "info";
    case Logger::Level::kWarn: return "warn";
    default: return "error";
  }
}
}  // namespace

void Logger::SetMinLevel(Level level) { min_level = level; }

void Logger::Log(Level level, std::string_view message) const {
  if (level < min_level.load()) return;
  // One fprintf per line so lines from several threads do not interleave.
  std::fprintf(stderr, "[%s] %s: %.*s\n", LevelName(level), name_.c_str(),
               static_cast<int>(message.size()), message.data());
}

bool Logger::WarnThrottled(Time now, Duration interval, std::string_view message) {
  if (last_throttled_ != Time::min() && now - last_throttled_ < interval) return false;
  last_throttled_ = now;
  Warn(message);
  return true;
}

}  // namespace activedoor::runtime
