// The hal's latch on its command path: door_mode from the state machine and the actuator_command
// of the law that mode selects. Both come from the control ECU; when it dies or stalls, the
// drives must stay in the safe state until a defined recovery, not until the next sample that
// happens to arrive. Rules, once per control cycle:
//
//   Loss (each latches):
//     source lost    door_mode was received once and is now older than door_mode_timeout, or
//                    its last writer is gone (left, or lost liveliness).
//     command stale  the fresh door mode selects a law whose newest command is older than
//                    command_timeout, although the law was selected for a whole command_timeout
//                    (CommandSelector's awaiting_answer is over).
//   While latched the door counts as in SAFE_STATE (the hal applies no law, the gate sees no
//   command: zero torque and brake), whatever the last door mode said.
//   Recovery (clears both), only while the door mode is fresh:
//     a) it selects no law (SAFE_STATE): the state machine holds the door in its safe state and
//        its own latched reset leads out of it; nobody owes the hal a command meanwhile; or
//     b) the selected law's commands were fresh (within command_timeout) in every cycle for
//        recovery_time: a command stream that came back without the mode passing SAFE_STATE.
//
// A restarted control ECU therefore brings the door back by one path: its state machine starts
// in SAFE_STATE (a fresh door mode without a law: rule a clears the latch), resets to READY once
// its inputs are clean, and impedance control's commands pass the gate from then on.
// Pure; time comes in as an argument (ns on the caller's clock).
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/msg/door_mode.h"

namespace activedoor::gate {

class CommandPathLatch {
 public:
  struct Input {
    std::int64_t now_ns = 0;
    bool door_mode_lost = false;  // received once, now stale or without a writer
    bool door_mode_fresh = false;
    msg::ControlLaw law = msg::LAW_NONE;  // of the fresh door mode
    bool command_fresh = false;           // the law's own newest command is within the timeout
    bool command_stale = false;           // ... is older, and the law is owed one
  };

  explicit CommandPathLatch(std::int64_t recovery_ns = 0) : recovery_ns_(recovery_ns) {}

  void Step(const Input& in);
  void Reset() { *this = CommandPathLatch(recovery_ns_); }

  bool latched() const { return source_lost_ || command_stale_; }
  bool source_lost() const { return source_lost_; }
  bool command_stale() const { return command_stale_; }

 private:
  std::int64_t recovery_ns_;
  bool source_lost_ = false;
  bool command_stale_ = false;
  std::optional<std::int64_t> fresh_since_ns_;  // start of the current run of fresh commands
};

}  // namespace activedoor::gate
