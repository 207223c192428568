// CommandSelector on its own: which source each law selects and what the gate then sees.
#include "activedoor/gate/command_selector.h"

#include <gtest/gtest.h>

namespace activedoor::gate {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTimeout = 10 * kMs;

msg::ActuatorCommand Command(msg::CommandSource source, double torque) {
  msg::ActuatorCommand c;
  c.source(source);
  c.mode(msg::ACTUATOR_MODE_TORQUE);
  c.torque({torque});
  return c;
}

TEST(CommandSelector, EachLawSelectsItsController) {
  EXPECT_EQ(CommandSelector::SourceFor(msg::LAW_MOTION_CONTROL),
            msg::COMMAND_SOURCE_MOTION_CONTROL);
  EXPECT_EQ(CommandSelector::SourceFor(msg::LAW_EMERGENCY_BRAKE),
            msg::COMMAND_SOURCE_MOTION_CONTROL);
  EXPECT_EQ(CommandSelector::SourceFor(msg::LAW_IMPEDANCE_CONTROL),
            msg::COMMAND_SOURCE_IMPEDANCE_CONTROL);
  EXPECT_FALSE(CommandSelector::SourceFor(msg::LAW_NONE));
}

TEST(CommandSelector, KeepsTheNewestCommandOfEverySource) {
  CommandSelector s;
  s.Store(Command(msg::COMMAND_SOURCE_MOTION_CONTROL, 1.0), 0);
  s.Store(Command(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL, 2.0), 1 * kMs);
  s.Store(Command(msg::COMMAND_SOURCE_MOTION_CONTROL, 3.0), 2 * kMs);
  auto motion = s.Select(msg::LAW_MOTION_CONTROL, 3 * kMs, kTimeout);
  ASSERT_NE(motion.command, nullptr);
  EXPECT_EQ(motion.command->torque()[0], 3.0);
  EXPECT_EQ(motion.age_ns, 1 * kMs);
  EXPECT_FALSE(motion.wrong_source);
  auto impedance = s.Select(msg::LAW_IMPEDANCE_CONTROL, 3 * kMs, kTimeout);
  ASSERT_NE(impedance.command, nullptr);
  EXPECT_EQ(impedance.command->torque()[0], 2.0);
  EXPECT_EQ(impedance.age_ns, 2 * kMs);
  EXPECT_FALSE(impedance.wrong_source);
}

TEST(CommandSelector, FreshCommandOfTheOtherSourceIsFlaggedWrongSource) {
  CommandSelector s;
  s.Store(Command(msg::COMMAND_SOURCE_MOTION_CONTROL, 4.0), 0);
  auto sel = s.Select(msg::LAW_IMPEDANCE_CONTROL, 1 * kMs, kTimeout);
  ASSERT_NE(sel.command, nullptr);
  EXPECT_TRUE(sel.wrong_source);
  EXPECT_TRUE(s.Select(msg::LAW_NONE, 1 * kMs, kTimeout).wrong_source);
}

TEST(CommandSelector, StaleCommandOfTheSelectedSourceIsHandedOnAsStale) {
  CommandSelector s;
  s.Store(Command(msg::COMMAND_SOURCE_MOTION_CONTROL, 4.0), 0);
  s.Store(Command(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL, 5.0), 0);
  auto sel = s.Select(msg::LAW_MOTION_CONTROL, 20 * kMs, kTimeout);
  ASSERT_NE(sel.command, nullptr);
  EXPECT_FALSE(sel.wrong_source) << "a stale other source is no reason for a mode block";
  EXPECT_EQ(sel.age_ns, 20 * kMs);
  EXPECT_EQ(sel.command->torque()[0], 4.0);
}

TEST(CommandSelector, StaleCommandIsAwaitedForOneTimeoutAfterItsLawBegins) {
  CommandSelector s;
  s.Store(Command(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL, 5.0), 0);
  s.Select(msg::LAW_NONE, 100 * kMs, kTimeout);  // safe state: nobody's command counts
  auto just_switched = s.Select(msg::LAW_IMPEDANCE_CONTROL, 101 * kMs, kTimeout);
  ASSERT_NE(just_switched.command, nullptr);
  EXPECT_EQ(just_switched.age_ns, 101 * kMs) << "still handed on as stale: the gate blocks it";
  EXPECT_TRUE(just_switched.awaiting_answer);
  EXPECT_TRUE(s.Select(msg::LAW_IMPEDANCE_CONTROL, 111 * kMs, kTimeout).awaiting_answer)
      << "a whole timeout after the switch";
  EXPECT_FALSE(s.Select(msg::LAW_IMPEDANCE_CONTROL, 112 * kMs, kTimeout).awaiting_answer)
      << "more than a timeout: the controller is late";
  s.Select(msg::LAW_MOTION_CONTROL, 113 * kMs, kTimeout);
  EXPECT_TRUE(s.Select(msg::LAW_IMPEDANCE_CONTROL, 114 * kMs, kTimeout).awaiting_answer)
      << "every switch starts the wait again";
  s.Store(Command(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL, 6.0), 115 * kMs);
  EXPECT_FALSE(s.Select(msg::LAW_IMPEDANCE_CONTROL, 116 * kMs, kTimeout).awaiting_answer);
}

TEST(CommandSelector, NothingHeldOrOnlyStaleOthersSelectsNothing) {
  CommandSelector s;
  EXPECT_EQ(s.Select(msg::LAW_MOTION_CONTROL, 0, kTimeout).command, nullptr);
  s.Store(Command(msg::COMMAND_SOURCE_IMPEDANCE_CONTROL, 5.0), 0);
  EXPECT_EQ(s.Select(msg::LAW_MOTION_CONTROL, 20 * kMs, kTimeout).command, nullptr);
  EXPECT_EQ(s.Select(msg::LAW_NONE, 20 * kMs, kTimeout).command, nullptr);
  s.Clear();
  EXPECT_EQ(s.Select(msg::LAW_IMPEDANCE_CONTROL, 0, kTimeout).command, nullptr);
}

}  // namespace
}  // namespace activedoor::gate
