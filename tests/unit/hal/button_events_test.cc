// ButtonEvents: one event per edge that means something, emergency first.
#include "activedoor/hal/button_events.h"

#include <gtest/gtest.h>

namespace activedoor::hal {
namespace {

using devices::ButtonSource;
using devices::RemoteButtons;

TEST(ButtonEvents, NoChangeIsNoEvent) {
  const RemoteButtons held{.auto_open = true, .push_open = true};
  EXPECT_TRUE(ButtonEvents(held, held).empty());
}

TEST(ButtonEvents, PressesOfTheTriggersAreEvents) {
  const RemoteButtons none;
  EXPECT_EQ(ButtonEvents(none, {.auto_open = true, .source = ButtonSource::kRemoteKey}),
            (std::vector<ButtonEvent>{{msg::REQUEST_AUTO_OPEN, true, msg::INPUT_REMOTE_KEY}}));
  EXPECT_EQ(ButtonEvents(none, {.auto_close = true}),
            (std::vector<ButtonEvent>{{msg::REQUEST_AUTO_CLOSE, true, msg::INPUT_DOOR_BUTTON}}));
}

TEST(ButtonEvents, ReleasingATriggerIsNoEvent) {
  EXPECT_TRUE(ButtonEvents({.auto_open = true}, {}).empty());
  EXPECT_TRUE(ButtonEvents({.emergency = true}, {}).empty());
}

TEST(ButtonEvents, PushButtonsReportBothEdges) {
  EXPECT_EQ(
      ButtonEvents({}, {.push_close = true, .source = ButtonSource::kInteriorButton}),
      (std::vector<ButtonEvent>{{msg::REQUEST_PUSH_CLOSE, true, msg::INPUT_INTERIOR_BUTTON}}));
  EXPECT_EQ(ButtonEvents({.push_open = true}, {}),
            (std::vector<ButtonEvent>{{msg::REQUEST_PUSH_OPEN, false, msg::INPUT_DOOR_BUTTON}}));
}

TEST(ButtonEvents, EmergencyComesFirstWhenPressedTogether) {
  const auto events = ButtonEvents({}, {.auto_open = true, .emergency = true});
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].request, msg::REQUEST_EMERGENCY_STOP);
  EXPECT_EQ(events[1].request, msg::REQUEST_AUTO_OPEN);
}

TEST(ButtonEvents, ExteriorButtonIsTheDoorButton) {
  EXPECT_EQ(InputOf(ButtonSource::kExteriorButton), msg::INPUT_DOOR_BUTTON);
  EXPECT_EQ(InputOf(ButtonSource::kInteriorButton), msg::INPUT_INTERIOR_BUTTON);
  EXPECT_EQ(InputOf(ButtonSource::kRemoteKey), msg::INPUT_REMOTE_KEY);
}

}  // namespace
}  // namespace activedoor::hal
