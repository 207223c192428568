#include "activedoor/gate/actuator_gate.h"

#include <cstdio>
#include <sstream>
#include <utility>

namespace activedoor::gate {
namespace {

constexpr std::pair<const char*, msg::DoorModeState> kModeNames[] = {
    {"READY", msg::MODE_READY},
    {"AUTO_OPEN", msg::MODE_AUTO_OPEN},
    {"AUTO_CLOSE", msg::MODE_AUTO_CLOSE},
    {"AUTO_PUSH_OPEN", msg::MODE_AUTO_PUSH_OPEN},
    {"AUTO_PUSH_CLOSE", msg::MODE_AUTO_PUSH_CLOSE},
    {"PUSH_STOP", msg::MODE_PUSH_STOP},
    {"REGULAR_STOP", msg::MODE_REGULAR_STOP},
    {"EMERGENCY_STOP", msg::MODE_EMERGENCY_STOP},
    {"HAND_MODE", msg::MODE_HAND_MODE},
    {"SAFE_STATE", msg::MODE_SAFE_STATE},
};

std::string FormatMs(std::int64_t ns) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(ns) * 1e-6);
  return text;
}

}  // namespace

can::Expected<std::uint32_t> ParseAllowedModes(const std::string& text) {
  std::uint32_t mask = 0;
  std::stringstream in(text);
  std::string token;
  while (std::getline(in, token, ',')) {
    const auto first = token.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    token = token.substr(first, token.find_last_not_of(" \t") - first + 1);
    bool found = false;
    for (const auto& [name, mode] : kModeNames) {
      if (token == name) {
        mask |= 1u << static_cast<unsigned>(mode);
        found = true;
      }
    }
    if (!found) {
      return can::Error{"parameter allowed_modes: unknown door mode '" + token +
                        "' (expected READY, AUTO_OPEN, ..., HAND_MODE, SAFE_STATE)"};
    }
  }
  return mask;
}

const char* ModeName(msg::DoorModeState state) {
  for (const auto& [name, mode] : kModeNames) {
    if (mode == state) return name;
  }
  return "?";
}

msg::GateDecision ToDecision(GateReason reason) {
  switch (reason) {
    case GateReason::kPassed:
    case GateReason::kBrake:
    case GateReason::kDisabled:
      return msg::GATE_PASSED;
    case GateReason::kSaturated:
      return msg::GATE_SATURATED;
    case GateReason::kRateLimited:
      return msg::GATE_RATE_LIMITED;
    case GateReason::kBlockedMode:
      return msg::GATE_BLOCKED_MODE;
    case GateReason::kBlockedStale:
      return msg::GATE_BLOCKED_STALE_INPUT;
    case GateReason::kBlockedSensor:
      return msg::GATE_BLOCKED_E2E;
    case GateReason::kBlockedFault:
      return msg::GATE_BLOCKED_FAULT;
  }
  return msg::GATE_BLOCKED_FAULT;
}

can::Expected<ActuatorGate> ActuatorGate::Create(const ActuatorGateConfig& config) {
  if (auto s = config.gate.Validate(); !s) return can::Error{s.message()};
  if (config.door_mode_timeout_ns <= 0 || config.recovery_ns < 0) {
    return can::Error{"actuator gate: door_mode_timeout must be > 0 and recovery time >= 0"};
  }
  return ActuatorGate(config);
}

void ActuatorGate::Reset() {
  commands_.Clear();
  latch_.Reset();
}

msg::LockRequest ActuatorGate::LockRequest(const msg::DoorMode* door_mode) const {
  // A latched command path is the safe state: the lock is neither released nor cinched.
  return door_mode && !latch_.latched() ? door_mode->lock_request() : msg::LOCK_REQUEST_NONE;
}

ActuatorGate::Output ActuatorGate::Step(const Input& in) {
  Output out;
  const GateInput gate_in = Select(in, out);
  out.drives = gate_.Step(gate_in);
  const GateReason reason = out.drives.reason;
  if (IsBlocked(reason)) ++rejections_;
  // A stale command or a mode that forbids torque is the normal standby of a working door;
  // every other block is a fault of the actuator path.
  const bool gate_fault = IsBlocked(reason) && reason != GateReason::kBlockedStale &&
                          reason != GateReason::kBlockedMode;
  out.state = gate_fault || latch_.latched() ? msg::ACTUATOR_STATE_FAULT
              : out.drives.enable            ? msg::ACTUATOR_STATE_ACTIVE
                                             : msg::ACTUATOR_STATE_STANDBY;
  return out;
}

GateInput ActuatorGate::Select(const Input& in, Output& out) {
  const msg::DoorMode* mode = in.door_mode;
  const std::int64_t now_ns = in.now_ns;
  const bool mode_stale = mode && now_ns - in.door_mode_received_ns > config_.door_mode_timeout_ns;
  const bool mode_lost = mode && (mode_stale || in.door_mode_writer_lost);
  const bool mode_fresh = mode && !mode_lost;
  const msg::ControlLaw law = mode_fresh ? mode->active_law() : msg::LAW_NONE;
  const std::int64_t timeout_ns = config_.gate.command_timeout_ns;
  const CommandSelector::Selection selection = commands_.Select(law, now_ns, timeout_ns);
  const bool own = selection.command != nullptr && !selection.wrong_source;
  latch_.Step(
      {.now_ns = now_ns,
       .door_mode_lost = mode_lost,
       .door_mode_fresh = mode_fresh,
       .law = law,
       .command_fresh = own && selection.age_ns <= timeout_ns,
       .command_stale = own && selection.age_ns > timeout_ns && !selection.awaiting_answer});

  if (latch_.command_stale()) {
    out.command_stale =
        "actuator_command older than " + FormatMs(timeout_ns) + " ms: zero torque, brake engaged";
  }
  if (latch_.source_lost()) {
    // Fixed text while the loss lasts (no ages).
    const std::optional<std::int64_t> newest = commands_.NewestAge(now_ns);
    std::string why = !mode_lost ? "door_mode back, awaiting recovery"
                      : mode_stale
                          ? "no door_mode for " + FormatMs(config_.door_mode_timeout_ns) + " ms"
                          : "the door_mode writer is gone";
    if (mode_lost) {
      why += std::string(" (last ") + ModeName(mode->state()) + ")";
      why += newest && *newest <= timeout_ns ? ", actuator_command still fresh"
                                             : ", actuator_command stale";
    }
    out.source_lost = "command source lost: " + why + ": SAFE_STATE, no torque, brake";
  }

  GateInput gate_in;
  gate_in.now_ns = now_ns;
  gate_in.sensors_valid = in.sensors_valid;
  gate_in.drive_fault = in.drive_fault;
  if (mode) {
    gate_in.have_door_mode = true;
    gate_in.door_mode =
        static_cast<std::uint32_t>(mode_fresh ? mode->state() : msg::MODE_SAFE_STATE);
  }
  if (latch_.latched()) return gate_in;  // the gate sees no command: kBlockedStale
  if (const msg::ActuatorCommand* cmd = selection.command) {
    gate_in.command_age_ns = selection.age_ns;
    gate_in.source_selected = !selection.wrong_source;
    gate_in.mode = cmd->mode() == msg::ACTUATOR_MODE_TORQUE  ? RequestedMode::kTorque
                   : cmd->mode() == msg::ACTUATOR_MODE_BRAKE ? RequestedMode::kBrake
                                                             : RequestedMode::kDisabled;
    gate_in.torque = cmd->torque();
    gate_in.torque_limit = cmd->torque_limit();
  }
  return gate_in;
}

}  // namespace activedoor::gate
