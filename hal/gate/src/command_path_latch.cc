#include "activedoor/gate/command_path_latch.h"

namespace activedoor::gate {

void CommandPathLatch::Step(const Input& in) {
  source_lost_ = source_lost_ || in.door_mode_lost;
  command_stale_ = command_stale_ || in.command_stale;
  if (!latched() || !in.door_mode_fresh) {
    fresh_since_ns_.reset();
    return;
  }
  if (in.law == msg::LAW_NONE) {  // rule a: the state machine holds the safe state
    Reset();
    return;
  }
  if (!in.command_fresh) {
    fresh_since_ns_.reset();
    return;
  }
  if (!fresh_since_ns_) fresh_since_ns_ = in.now_ns;
  if (in.now_ns - *fresh_since_ns_ >= recovery_ns_) Reset();  // rule b
}

}  // namespace activedoor::gate
