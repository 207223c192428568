// door.state_machine: the discrete state control of one door (thesis 5.2.3.1). Evaluates
// DoorModeLogic once per door estimate (1 kHz), and once more whenever a watched component's
// health changes or the estimate stream goes silent, and publishes the mode with the control
// law it selects, the goal of the automatic motion and the lock request.
//
// Inputs
//   door_estimate    (control)     position, velocity, valid; a deadline miss or a lost writer
//                                  is a FAULT until the next estimate arrives
//   user_command     (command)     requests; one event per sample
//   sensor_frame     (control)     touch and latch_state (each only while its valid_mask bit is
//                                  set; otherwise touch off, latch UNKNOWN)
//   clamping_warning (control)     level
//   collision_state  (control)     danger_level
//   component_health (diagnostics) an ERROR/FATAL fault, or lifecycle ERROR, of a component in
//                                  `fault_sources` is a FAULT while it lasts, except the
//                                  degradations listed in `tolerated_faults` (the runtime marks
//                                  every fault ERROR, so severity alone cannot tell them apart)
// Output
//   door_mode        (state)       on every change and every 100 ms; last_transition filled,
//                                  safe_state_entries / safe_state_recoveries counted.
//                                  target_position: 1 element in the automatic modes (while an
//                                  opening waits for the latch: the position where it waits),
//                                  empty otherwise
#pragma once

#include <map>
#include <string>
#include <vector>

#include "activedoor/msg/clamping_warning.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/health.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/user_command.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/state_machine/door_mode_logic.h"

namespace activedoor::state_machine {

// Health: fault kFaultSafeStateLatched while a SAFE_STATE that a FAULT entered is latched; its
// message names the entry and recovery counts and the way out.
class DoorStateMachineComponent final : public runtime::Component {
 public:
  explicit DoorStateMachineComponent(runtime::ComponentContext context);

  enum FaultCode : std::uint32_t { kFaultSafeStateLatched = 1 };

  // The instance names `fault_sources` lists, parsed on configure.
  const std::vector<std::string>& fault_sources() const { return fault_source_names_; }

  // Whether a ComponentHealth's component_name is one of `sources`: equal to an entry, or its
  // last segment after '/' or '.' is (so "ecu/hal" and "front_left.hal" count as "hal").
  static bool IsFaultSource(const std::string& component_name,
                            const std::vector<std::string>& sources);

  // One entry of `tolerated_faults`: a fault code of one component that does not stop the door.
  struct ToleratedFault {
    std::string component;
    std::uint32_t code = 0;
    bool operator==(const ToleratedFault&) const = default;
  };
  const std::vector<ToleratedFault>& tolerated_faults() const { return tolerated_; }

 private:
  runtime::Status OnConfigure() override;
  runtime::Status OnActivate() override;

  void OnEstimate(const msg::DoorEstimate& estimate);
  void OnUserCommand(const msg::UserCommand& command);
  void OnHealth(const msg::ComponentHealth& health);
  void OnEstimateSilent(const char* why);
  // Runs one cycle of the logic; publishes when the outputs changed, or always on the heartbeat.
  void Evaluate(bool heartbeat);
  void ReportLatch();

  // clang-format off
  runtime::Parameter<double> max_opening_{*this, {.name = "max_opening", .unit = "rad",
      .default_value = 1.2, .min = 0.1, .max = 2.0,
      .description = "fully open: goal of auto open without a target and of push open"}};
  runtime::Parameter<double> standstill_speed_{*this, {.name = "standstill_speed",
      .unit = "rad/s", .default_value = 0.02, .min = 0.001, .max = 0.5,
      .description = "below this |velocity| the door is at rest"}};
  runtime::Parameter<double> standstill_dwell_{*this, {.name = "standstill_dwell", .unit = "s",
      .default_value = 0.1, .min = 0.0, .max = 5.0,
      .description = "at rest this long finishes a stop or a motion at its goal"}};
  runtime::Parameter<double> target_tolerance_{*this, {.name = "target_tolerance", .unit = "rad",
      .default_value = 0.01, .min = 0.0001, .max = 0.2,
      .description = "|position - goal| that counts as goal reached"}};
  runtime::Parameter<double> stall_time_{*this, {.name = "stall_time", .unit = "s",
      .default_value = 0.5, .min = 0.05, .max = 30.0,
      .description = "an automatic motion at rest this long finishes short of its goal"}};
  runtime::Parameter<double> hand_dwell_{*this, {.name = "hand_dwell", .unit = "s",
      .default_value = 1.0, .min = 0.0, .max = 60.0,
      .description = "hand mode returns to ready when let go and at rest this long"}};
  runtime::Parameter<double> reverse_distance_{*this, {.name = "reverse_distance", .unit = "rad",
      .default_value = 0.2, .min = 0.0, .max = 1.0,
      .description = "opening after a clamping stop while closing (stop and reverse)"}};
  runtime::Parameter<double> release_timeout_{*this, {.name = "release_timeout", .unit = "s",
      .default_value = 2.0, .min = 0.1, .max = 30.0,
      .description = "an opening waits this long for the latch to release, then gives up"}};
  runtime::Parameter<bool> clamping_warning_stops_short_{*this, {
      .name = "clamping_warning_stops_short", .default_value = false,
      .description = "a clamping WARNING while closing brakes short (EMERGENCY_STOP) like a STOP "
                     "instead of a Regular Stop; for warnings that come too late for a smooth stop"}};
  runtime::Parameter<bool> auto_reset_{*this, {.name = "auto_reset", .default_value = true,
      .description = "leave SAFE_STATE by itself once the inputs are clean for reset_time or "
                     "recovery_time (otherwise only a STOP request resets)"}};
  runtime::Parameter<double> reset_time_{*this, {.name = "reset_time", .unit = "s",
      .default_value = 0.1, .min = 0.0, .max = 60.0,
      .description = "start-up SAFE_STATE: inputs clean this long before the automatic reset"}};
  runtime::Parameter<double> recovery_time_{*this, {.name = "recovery_time", .unit = "s",
      .default_value = 0.5, .min = 0.1, .max = 60.0,
      .description = "SAFE_STATE after a fault (latched): every input clean this long before "
                     "the automatic reset; longer than one stale period (estimate_timeout)"}};
  runtime::Parameter<double> estimate_timeout_{*this, {.name = "estimate_timeout", .unit = "s",
      .default_value = 0.02, .min = 0.001, .max = 1.0,
      .description = "an estimate older than this is silent (checked on the heartbeat)"}};
  runtime::Parameter<std::string> fault_sources_{*this, {.name = "fault_sources",
      .default_value = std::string("hal,estimator,state_estimation,motion_control"),
      .description = "comma-separated instance names whose ERROR/FATAL faults are a FAULT"}};

  runtime::Parameter<std::string> tolerated_faults_{*this, {.name = "tolerated_faults",
      .default_value = std::string("hal:2,hal:9,hal:10,hal:11,hal:12"),
      .description = "comma-separated component:code faults that are degradations, not a FAULT "
                     "(hal 2: inclination invalid, 9: latch state unknown, 10: buttons lost, "
                     "11: ultrasonic array lost, 12: ultrasonic array blind or faulty)"}};
  // clang-format on

  runtime::Input<msg::DoorEstimate> estimate_{
      *this, "door_estimate", "control", [this](const msg::DoorEstimate& e) { OnEstimate(e); }};
  runtime::Input<msg::UserCommand> user_command_{
      *this, "user_command", "command", [this](const msg::UserCommand& c) { OnUserCommand(c); }};
  runtime::Input<msg::SensorFrame> sensor_frame_{*this, "sensor_frame", "control"};
  runtime::Input<msg::ClampingWarning> clamping_{*this, "clamping_warning", "control"};
  runtime::Input<msg::CollisionState> collision_{*this, "collision_state", "control"};
  runtime::Input<msg::ComponentHealth> health_{
      *this, "component_health", "diagnostics",
      [this](const msg::ComponentHealth& h) { OnHealth(h); }};
  runtime::Output<msg::DoorMode> door_mode_{*this, "door_mode", "state"};
  runtime::Timer heartbeat_{*this, "heartbeat", std::chrono::milliseconds(100),
                            [this] { Evaluate(true); }};

  ModeParameters parameters_;
  std::unique_ptr<DoorModeLogic> logic_;
  std::vector<std::string> fault_source_names_;
  std::vector<ToleratedFault> tolerated_;
  std::map<std::string, bool> source_faulty_;  // by component_name
  std::optional<UserEvent> pending_event_;
  bool estimate_silent_ = false;
  msg::DoorMode out_;
  bool published_ = false;
};

}  // namespace activedoor::state_machine
