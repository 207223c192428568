#include "activedoor/gate/safety_gate.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace activedoor::gate {

const char* ToString(GateReason reason) {
  switch (reason) {
    case GateReason::kPassed:
      return "passed";
    case GateReason::kSaturated:
      return "saturated";
    case GateReason::kRateLimited:
      return "rate limited";
    case GateReason::kBrake:
      return "brake requested";
    case GateReason::kDisabled:
      return "disabled requested";
    case GateReason::kBlockedMode:
      return "blocked: door mode does not allow energising";
    case GateReason::kBlockedStale:
      return "blocked: command stale or missing";
    case GateReason::kBlockedSensor:
      return "blocked: sensor data stale or E2E invalid";
    case GateReason::kBlockedFault:
      return "blocked: drive fault";
  }
  return "?";
}

bool IsBlocked(GateReason reason) {
  return reason == GateReason::kBlockedMode || reason == GateReason::kBlockedStale ||
         reason == GateReason::kBlockedSensor || reason == GateReason::kBlockedFault;
}

can::Status SafetyGateConfig::Validate() const {
  if (joints < 1 || joints > static_cast<int>(kMaxGateJoints)) {
    return can::Error{"safety gate: joints must be 1.." + std::to_string(kMaxGateJoints) +
                      ", got " + std::to_string(joints)};
  }
  if (!(torque_limit > 0.0) || !std::isfinite(torque_limit)) {
    return can::Error{"safety gate: torque_limit must be > 0 Nm, got " +
                      std::to_string(torque_limit)};
  }
  if (!(rate_limit > 0.0) || !std::isfinite(rate_limit)) {
    return can::Error{"safety gate: rate_limit must be > 0 Nm/s, got " +
                      std::to_string(rate_limit)};
  }
  if (command_timeout_ns <= 0) {
    return can::Error{"safety gate: command_timeout must be > 0, got " +
                      std::to_string(command_timeout_ns) + " ns"};
  }
  return {};
}

can::Expected<SafetyGate> SafetyGate::Create(const SafetyGateConfig& config) {
  if (auto s = config.Validate(); !s) return can::Error{s.message()};
  return SafetyGate(config);
}

GateOutput SafetyGate::Block(GateReason reason, std::int64_t now_ns) {
  last_torque_.fill(0.0);
  last_now_ns_ = now_ns;
  GateOutput out;
  out.reason = reason;
  return out;
}

GateOutput SafetyGate::Step(const GateInput& in) {
  if (in.drive_fault) return Block(GateReason::kBlockedFault, in.now_ns);
  if (!in.sensors_valid) return Block(GateReason::kBlockedSensor, in.now_ns);
  if (!in.command_age_ns || *in.command_age_ns > config_.command_timeout_ns ||
      *in.command_age_ns < 0) {
    return Block(GateReason::kBlockedStale, in.now_ns);
  }
  if (!in.have_door_mode || in.door_mode >= 32 ||
      (config_.allowed_modes & (1u << in.door_mode)) == 0 || !in.source_selected) {
    return Block(GateReason::kBlockedMode, in.now_ns);
  }
  if (in.mode != RequestedMode::kTorque) {
    GateOutput out = Block(
        in.mode == RequestedMode::kBrake ? GateReason::kBrake : GateReason::kDisabled, in.now_ns);
    out.brake_release = in.mode == RequestedMode::kDisabled;
    return out;
  }

  const double dt_s =
      last_now_ns_
          ? static_cast<double>(std::max<std::int64_t>(in.now_ns - *last_now_ns_, 0)) * 1e-9
          : 0.0;
  const double max_step = config_.rate_limit * dt_s;
  GateOutput out;
  out.enable = true;
  out.brake_release = true;
  out.reason = GateReason::kPassed;
  for (int j = 0; j < config_.joints; ++j) {
    const auto i = static_cast<std::size_t>(j);
    double requested = i < in.torque.size() ? in.torque[i] : 0.0;
    if (!std::isfinite(requested)) requested = 0.0;
    double limit = config_.torque_limit;
    if (i < in.torque_limit.size() && in.torque_limit[i] > 0.0) {
      limit = std::min(limit, in.torque_limit[i]);
    }
    double t = std::clamp(requested, -limit, limit);
    if (t != requested) out.reason = GateReason::kSaturated;
    const double previous = last_torque_[i];
    const double limited = std::clamp(t, previous - max_step, previous + max_step);
    if (limited != t) out.reason = GateReason::kRateLimited;
    out.torque[i] = limited;
  }
  last_torque_ = out.torque;
  last_now_ns_ = in.now_ns;
  return out;
}

}  // namespace activedoor::gate
