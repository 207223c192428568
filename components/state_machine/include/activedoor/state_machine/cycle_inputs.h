// What the state machine reads once per control cycle, in plain types (the component fills it
// from door_estimate, user_command, sensor_frame, clamping_warning, collision_state and
// component_health).
#pragma once

#include <optional>

#include "activedoor/state_machine/modes.h"

namespace activedoor::state_machine {

// A user request (UserCommand::request), in the order of msg::UserRequest.
enum class Request : std::uint8_t {
  kNone,
  kAutoOpen,
  kAutoClose,
  kPushOpen,  // held: `active` true while pressed, false when released
  kPushClose,
  kStop,
  kEmergencyStop,
};

// One user command that arrived since the previous cycle.
struct UserEvent {
  Request request = Request::kNone;
  bool active = false;           // push requests: still pressed
  std::optional<double> target;  // [rad] requested goal; none = fully open / closed
};

enum class ClampLevel : std::uint8_t { kNone, kWarning, kStop };
enum class Danger : std::uint8_t { kNone, kWarning, kStop, kCollision };

struct CycleInputs {
  double time = 0.0;  // [s] on the component's clock
  // Door estimate.
  double position = 0.0;  // [rad]
  double velocity = 0.0;  // [rad/s]
  bool estimate_valid = false;
  bool estimate_fresh = false;  // false after a deadline miss, a lost writer or a timeout
  // User and sensors.
  std::optional<UserEvent> user_event;
  bool touch = false;
  Latch latch = Latch::kUnknown;
  ClampLevel clamping = ClampLevel::kNone;
  Danger danger = Danger::kNone;
  // A watched component (hal, estimator, motion control) reports an ERROR or FATAL fault.
  bool component_fault = false;
};

}  // namespace activedoor::state_machine
