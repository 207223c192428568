// RemoteControl_Buttons -> user_command: the hal publishes a UserCommand per button edge, not
// per frame (user_command is an event topic). What counts (thesis 5.2.3.1):
//   Emergency pressed              -> REQUEST_EMERGENCY_STOP  (first: it wins over the rest)
//   AutoOpen / AutoClose pressed   -> REQUEST_AUTO_OPEN / REQUEST_AUTO_CLOSE
//   PushOpen / PushClose pressed   -> REQUEST_PUSH_OPEN / _CLOSE with active = true
//   PushOpen / PushClose released  -> the same request with active = false
// Releasing Emergency, AutoOpen or AutoClose is no event. Buttons_Source gives the input:
// RemoteKey -> INPUT_REMOTE_KEY, InteriorButton -> INPUT_INTERIOR_BUTTON, ExteriorButton and
// None -> INPUT_DOOR_BUTTON.
#pragma once

#include <vector>

#include "activedoor/devices/remote_control.h"
#include "activedoor/msg/user_command.h"

namespace activedoor::hal {

struct ButtonEvent {
  msg::UserRequest request = msg::REQUEST_NONE;
  bool active = false;
  msg::UserInput input = msg::INPUT_DOOR_BUTTON;
  bool operator==(const ButtonEvent&) const = default;
};

// The events from `before` to `now`, in priority order.
std::vector<ButtonEvent> ButtonEvents(const devices::RemoteButtons& before,
                                      const devices::RemoteButtons& now);

msg::UserInput InputOf(devices::ButtonSource source);

// The buttons as last published (all released at first), and the events of each change.
class ButtonTracker {
 public:
  std::vector<ButtonEvent> Update(const devices::RemoteButtons& now);
  // A remote control that went silent must not keep a push-open/close motion going: every
  // button released (the source kept).
  std::vector<ButtonEvent> ReleaseHeld();

 private:
  devices::RemoteButtons last_;
};

}  // namespace activedoor::hal
