// The last safety gate before the drives: every cycle it turns the requested torque per joint
// into the torque that is sent, with enable and brake. Rules, in order (the first that blocks
// wins; a block means torque 0, output stage off, holding brake engaged, at once):
//   1. a drive reports a fault                          -> kBlockedFault
//   2. sensor data is stale or failed its E2E check     -> kBlockedSensor
//   3. no command yet, or the command is older than command_timeout_ns -> kBlockedStale
//   4. the door mode is not in allowed_modes, or the command comes from a controller the
//      mode's control law does not select (source_selected false) -> kBlockedMode
//   5. the command asks for brake (short stop)          -> kBrake: torque 0, brake engaged
//      the command asks for disabled                    -> kDisabled: torque 0, brake released
//   6. |torque| > min(torque_limit, requested limit)    -> clipped, kSaturated
//   7. |torque - previous sent torque| > rate_limit * dt -> clipped, kRateLimited
// A block is never slowed down by the rate limit, and after a block (or brake/disabled) the
// torque ramps up from zero again. The requested torque limit can only lower torque_limit;
// a non-finite request counts as 0. Pure and deterministic; time comes in as an argument.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "activedoor/can/status.h"

namespace activedoor::gate {

inline constexpr std::size_t kMaxGateJoints = 8;

enum class GateReason {
  kPassed,
  kSaturated,
  kRateLimited,
  kBrake,
  kDisabled,
  kBlockedMode,
  kBlockedStale,
  kBlockedSensor,
  kBlockedFault,
};
const char* ToString(GateReason reason);
// True for the reasons that block the command (torque 0, brake).
bool IsBlocked(GateReason reason);

enum class RequestedMode { kDisabled, kTorque, kBrake };

struct SafetyGateConfig {
  int joints = 1;                                // 1..kMaxGateJoints
  double torque_limit = 50.0;                    // [Nm] > 0
  double rate_limit = 2000.0;                    // [Nm/s] > 0
  std::int64_t command_timeout_ns = 10'000'000;  // [ns] > 0
  std::uint32_t allowed_modes = 0;               // bit (1 << mode) set: the mode may energise
  // Ok, or an error naming the field and its value.
  can::Status Validate() const;
};

struct GateInput {
  std::int64_t now_ns = 0;
  RequestedMode mode = RequestedMode::kDisabled;
  std::span<const double> torque;        // [Nm] requested per joint (missing joints: 0)
  std::span<const double> torque_limit;  // [Nm] requested limit per joint, <= 0 or missing: none
  std::optional<std::int64_t> command_age_ns;  // nullopt: no command received yet
  std::uint32_t door_mode = 0;                 // index of the door mode (bit in allowed_modes)
  bool have_door_mode = false;
  bool source_selected = true;  // false: the command is not from the law the mode selects
  bool sensors_valid = false;
  bool drive_fault = false;
};

struct GateOutput {
  std::array<double, kMaxGateJoints> torque{};  // [Nm] to send
  bool enable = false;                          // output stage on
  bool brake_release = false;                   // false: holding brake engaged
  GateReason reason = GateReason::kBlockedStale;
};

class SafetyGate {
 public:
  // `config` must be valid (Validate); Create checks it.
  explicit SafetyGate(const SafetyGateConfig& config) : config_(config) {}
  static can::Expected<SafetyGate> Create(const SafetyGateConfig& config);

  GateOutput Step(const GateInput& input);
  const SafetyGateConfig& config() const { return config_; }
  // The torque sent last (the rate limit's reference); zero after a block.
  const std::array<double, kMaxGateJoints>& last_torque() const { return last_torque_; }

 private:
  GateOutput Block(GateReason reason, std::int64_t now_ns);

  SafetyGateConfig config_;
  std::array<double, kMaxGateJoints> last_torque_{};
  std::optional<std::int64_t> last_now_ns_;
};

}  // namespace activedoor::gate
