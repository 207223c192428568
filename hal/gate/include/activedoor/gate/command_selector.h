// Which actuator_command the safety gate sees. Motion control and impedance control both
// publish actuator_command; the door mode's active law decides whose command may reach the
// drives (the mode -> law table of the state machine):
//   LAW_MOTION_CONTROL, LAW_EMERGENCY_BRAKE -> COMMAND_SOURCE_MOTION_CONTROL
//   LAW_IMPEDANCE_CONTROL                   -> COMMAND_SOURCE_IMPEDANCE_CONTROL
//   LAW_NONE (safe state)                   -> nobody
// The selector keeps the newest command of every source with its arrival time, so a law
// switch picks up the right controller at once and never replays the other one's torque. A
// controller learns of its law from the same door mode as the hal, so right after a switch the
// selected source's newest command is the one from before (stale): that is no fault until the
// law has been selected for a whole command timeout.
// Time comes in as an argument (ns on the caller's clock).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"

namespace activedoor::gate {

class CommandSelector {
 public:
  // The source whose commands `law` lets through; nullopt for LAW_NONE (and unknown laws).
  static std::optional<msg::CommandSource> SourceFor(msg::ControlLaw law);

  struct Selection {
    // The command to gate, nullptr when none is held. When `wrong_source` it is the other
    // source's fresh command: the gate must reject it (GATE_BLOCKED_MODE).
    const msg::ActuatorCommand* command = nullptr;
    std::int64_t age_ns = 0;    // now - arrival of `command`
    bool wrong_source = false;  // a fresh command came from a source the law does not select
    // `command` is the selected source's stale one, but its law began at most timeout_ns ago:
    // the gate blocks it, and nobody is at fault yet.
    bool awaiting_answer = false;
  };

  // Remembers `command` as the newest of its source (sources outside the enum are ignored).
  void Store(const msg::ActuatorCommand& command, std::int64_t received_ns);
  // Rules, first match wins: the selected source's command if it is at most timeout_ns old;
  // else the freshest other command within timeout_ns, flagged wrong_source; else the selected
  // source's stale command (the gate blocks it as stale); else nothing. A `law` other than the
  // previous call's begins at now_ns.
  Selection Select(msg::ControlLaw law, std::int64_t now_ns, std::int64_t timeout_ns);
  // Age of the newest command of any source; nullopt when none is held.
  std::optional<std::int64_t> NewestAge(std::int64_t now_ns) const;
  // Forgets every command and the law (the next activation starts without any).
  void Clear() {
    held_ = {};
    law_.reset();
  }

 private:
  struct Held {
    msg::ActuatorCommand command;
    std::int64_t received_ns = 0;
  };
  static constexpr std::size_t kSources = msg::COMMAND_SOURCE_SAFETY + 1;
  std::array<std::optional<Held>, kSources> held_{};
  std::optional<msg::ControlLaw> law_;  // of the previous Select
  std::int64_t law_since_ns_ = 0;
};

}  // namespace activedoor::gate
