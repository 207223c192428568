#include "activedoor/hal/button_events.h"

namespace activedoor::hal {

msg::UserInput InputOf(devices::ButtonSource source) {
  switch (source) {
    case devices::ButtonSource::kRemoteKey:
      return msg::INPUT_REMOTE_KEY;
    case devices::ButtonSource::kInteriorButton:
      return msg::INPUT_INTERIOR_BUTTON;
    case devices::ButtonSource::kExteriorButton:
    case devices::ButtonSource::kNone:
      return msg::INPUT_DOOR_BUTTON;
  }
  return msg::INPUT_DOOR_BUTTON;
}

std::vector<ButtonEvent> ButtonEvents(const devices::RemoteButtons& before,
                                      const devices::RemoteButtons& now) {
  std::vector<ButtonEvent> events;
  const msg::UserInput input = InputOf(now.source);
  const auto pressed = [](bool b, bool n) { return n && !b; };
  if (pressed(before.emergency, now.emergency)) {
    events.push_back({msg::REQUEST_EMERGENCY_STOP, true, input});
  }
  if (pressed(before.auto_open, now.auto_open)) {
    events.push_back({msg::REQUEST_AUTO_OPEN, true, input});
  }
  if (pressed(before.auto_close, now.auto_close)) {
    events.push_back({msg::REQUEST_AUTO_CLOSE, true, input});
  }
  if (before.push_open != now.push_open) {
    events.push_back({msg::REQUEST_PUSH_OPEN, now.push_open, input});
  }
  if (before.push_close != now.push_close) {
    events.push_back({msg::REQUEST_PUSH_CLOSE, now.push_close, input});
  }
  return events;
}

std::vector<ButtonEvent> ButtonTracker::Update(const devices::RemoteButtons& now) {
  if (now == last_) return {};
  std::vector<ButtonEvent> events = ButtonEvents(last_, now);
  last_ = now;
  return events;
}

std::vector<ButtonEvent> ButtonTracker::ReleaseHeld() {
  devices::RemoteButtons released = last_;
  released.auto_open = released.auto_close = released.push_open = released.push_close =
      released.emergency = false;
  return Update(released);
}

}  // namespace activedoor::hal
