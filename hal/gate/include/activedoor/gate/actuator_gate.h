// The hal's whole gate between the control ECU's topics and the drives, once per control
// cycle, in this order:
//   1. CommandSelector: which actuator_command the door mode's active law lets through;
//   2. CommandPathLatch: a lost door_mode (stale, or its writer gone) or a stale command of
//      the selected law latches the safe state until a defined recovery (faults 8 and 13 of
//      the hal, with the texts of CommandStaleFault / SourceLostFault);
//   3. SafetyGate: mode, freshness, saturation and rate limit of the torque sent.
// While the command path is latched the door counts as in SAFE_STATE: the gate sees no
// command (kBlockedStale) and the lock request is NONE. Pure; time comes in as an argument.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "activedoor/can/status.h"
#include "activedoor/gate/command_path_latch.h"
#include "activedoor/gate/command_selector.h"
#include "activedoor/gate/safety_gate.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"

namespace activedoor::gate {

// `text` is a comma-separated list of door modes without MODE_ (READY, ..., SAFE_STATE):
// the bit mask of SafetyGateConfig::allowed_modes. Errors name parameter allowed_modes.
can::Expected<std::uint32_t> ParseAllowedModes(const std::string& text);
// "AUTO_OPEN" for MODE_AUTO_OPEN; "?" for a value outside the enum.
const char* ModeName(msg::DoorModeState state);
// actuator_status.gate_decision of a gate reason.
msg::GateDecision ToDecision(GateReason reason);

struct ActuatorGateConfig {
  SafetyGateConfig gate;
  std::int64_t door_mode_timeout_ns = 300'000'000;  // older (or writer gone): source lost
  std::int64_t recovery_ns = 20'000'000;  // fresh commands for this long end a latch (rule b)
};

class ActuatorGate {
 public:
  static can::Expected<ActuatorGate> Create(const ActuatorGateConfig& config);

  struct Input {
    std::int64_t now_ns = 0;
    const msg::DoorMode* door_mode = nullptr;  // newest sample, nullptr before the first
    std::int64_t door_mode_received_ns = 0;
    bool door_mode_writer_lost = false;  // no live writer since the newest sample
    bool sensors_valid = false;
    bool drive_fault = false;
  };
  struct Output {
    GateOutput drives;
    msg::ActuatorState state = msg::ACTUATOR_STATE_FAULT;  // for actuator_status
    // Fault texts while the cause lasts, nullopt when clear. Fixed while nothing changes, so a
    // health topic is not republished every cycle.
    std::optional<std::string> command_stale;
    std::optional<std::string> source_lost;
  };

  // Remembers `command` as its source's newest (arrival on the caller's clock).
  void Store(const msg::ActuatorCommand& command, std::int64_t received_ns) {
    commands_.Store(command, received_ns);
  }
  Output Step(const Input& in);
  // The door lock request that may go out: NONE while the command path is latched.
  msg::LockRequest LockRequest(const msg::DoorMode* door_mode) const;
  // Forgets every command and latch (a new activation starts without any).
  void Reset();
  // The next Step ramps the torque up from zero (after the drives were switched off).
  void RestartRamp() { gate_ = SafetyGate(gate_.config()); }
  bool latched() const { return latch_.latched(); }
  std::uint32_t rejections() const { return rejections_; }  // blocked cycles since Create

 private:
  explicit ActuatorGate(const ActuatorGateConfig& config)
      : config_(config), gate_(config.gate), latch_(config.recovery_ns) {}
  GateInput Select(const Input& in, Output& out);

  ActuatorGateConfig config_;
  SafetyGate gate_;
  CommandSelector commands_;
  CommandPathLatch latch_;
  std::uint32_t rejections_ = 0;
};

}  // namespace activedoor::gate
