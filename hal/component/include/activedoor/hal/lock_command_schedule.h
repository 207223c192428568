// When DoorLock_Command goes out: every cycle time of the message (20 ms) with the current
// request, and at once when the request changes, but not sooner than min_gap after the last
// frame: the bus-load budget (doc/can-bus-load.md) counts event frames at that rate at most.
// Time is passed in.
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/msg/door_mode.h"

namespace activedoor::hal {

class LockCommandSchedule {
 public:
  LockCommandSchedule(std::int64_t period_ns, std::int64_t min_gap_ns)
      : period_ns_(period_ns), min_gap_ns_(min_gap_ns) {}

  bool Due(msg::LockRequest request, std::int64_t now_ns) const {
    const std::int64_t since = now_ns - sent_ns_;
    if (sent_ == request && since < period_ns_) return false;
    return !sent_ || since >= min_gap_ns_;
  }
  void Sent(msg::LockRequest request, std::int64_t now_ns) {
    sent_ = request;
    sent_ns_ = now_ns;
  }

 private:
  std::int64_t period_ns_;
  std::int64_t min_gap_ns_;
  std::optional<msg::LockRequest> sent_;
  std::int64_t sent_ns_ = 0;
};

}  // namespace activedoor::hal
