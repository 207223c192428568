#include "activedoor/hal/gate_parameters.h"

namespace activedoor::hal {

GateParameters::GateParameters(runtime::Component& owner)
    : torque_limit_(owner, {.name = "torque_limit",
                            .unit = "Nm",
                            .default_value = 50.0,
                            .min = 0.1,
                            .max = 150.0,
                            .description = "saturation of the torque sent to each drive"}),
      rate_limit_(owner, {.name = "rate_limit",
                          .unit = "Nm/s",
                          .default_value = 2000.0,
                          .min = 1.0,
                          .max = 1.0e6,
                          .description = "maximum change of the torque sent to each drive"}),
      command_timeout_ms_(
          owner, {.name = "command_timeout",
                  .unit = "ms",
                  .default_value = 10.0,
                  .min = 1.0,
                  .max = 1000.0,
                  .description = "an actuator command older than this gives zero torque and "
                                 "brake"}),
      // The state machine publishes door_mode on every change and every 100 ms (reliable):
      // three heartbeats without one means it is gone, long before anybody would trust its
      // mode again.
      door_mode_timeout_ms_(
          owner, {.name = "door_mode_timeout",
                  .unit = "ms",
                  .default_value = 300.0,
                  .min = 1.0,
                  .max = 10000.0,
                  .description = "a door_mode older than this (or without a writer) is lost: "
                                 "the door counts as in SAFE_STATE, fault 13, until the "
                                 "command path recovers"}),
      command_recovery_time_ms_(
          owner, {.name = "command_recovery_time",
                  .unit = "ms",
                  .default_value = 20.0,
                  .min = 0.0,
                  .max = 1000.0,
                  .description = "after a lost command path (faults 8, 13): fresh commands of "
                                 "the selected law for this long before the gate passes them "
                                 "(SAFE_STATE clears at once)"}),
      allowed_modes_(
          owner,
          {.name = "allowed_modes",
           // READY: impedance control's notch holds the door; EMERGENCY_STOP: the bang-bang
           // stop needs torque. SAFE_STATE is never allowed by default.
           .default_value = std::string("READY,AUTO_OPEN,AUTO_CLOSE,AUTO_PUSH_OPEN,"
                                        "AUTO_PUSH_CLOSE,PUSH_STOP,REGULAR_STOP,EMERGENCY_STOP,"
                                        "HAND_MODE"),
           .description = "door modes (DoorModeState without MODE_) in which the drives may be "
                          "energised, comma-separated"}) {}

runtime::Expected<gate::ActuatorGateConfig> GateParameters::Config(int joints) const {
  auto modes = gate::ParseAllowedModes(allowed_modes_.value());
  if (!modes) return runtime::Error{modes.message()};
  const auto ns = [](double ms) { return static_cast<std::int64_t>(ms * 1e6); };
  return gate::ActuatorGateConfig{.gate = {.joints = joints,
                                           .torque_limit = torque_limit_,
                                           .rate_limit = rate_limit_,
                                           .command_timeout_ns = ns(command_timeout_ms_),
                                           .allowed_modes = *modes},
                                  .door_mode_timeout_ns = ns(door_mode_timeout_ms_),
                                  .recovery_ns = ns(command_recovery_time_ms_)};
}

}  // namespace activedoor::hal
