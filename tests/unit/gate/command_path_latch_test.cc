// CommandPathLatch on its own: what latches, and the two ways out.
#include "activedoor/gate/command_path_latch.h"

#include <gtest/gtest.h>

namespace activedoor::gate {
namespace {

using Input = CommandPathLatch::Input;
constexpr std::int64_t kMs = 1'000'000;

Input Fresh(std::int64_t t_ms, msg::ControlLaw law = msg::LAW_MOTION_CONTROL) {
  return {.now_ns = t_ms * kMs, .door_mode_fresh = true, .law = law, .command_fresh = true};
}

TEST(CommandPathLatch, FreshModeAndCommandsNeverLatch) {
  CommandPathLatch latch(20 * kMs);
  for (int t = 0; t < 100; ++t) latch.Step(Fresh(t));
  EXPECT_FALSE(latch.latched());
}

TEST(CommandPathLatch, StaleCommandLatchesUntilCommandsWereFreshForTheRecoveryTime) {
  CommandPathLatch latch(20 * kMs);
  latch.Step({.now_ns = 0,
              .door_mode_fresh = true,
              .law = msg::LAW_MOTION_CONTROL,
              .command_stale = true});
  ASSERT_TRUE(latch.command_stale());
  for (int t = 1; t <= 20; ++t) {
    latch.Step(Fresh(t));
    EXPECT_TRUE(latch.latched()) << t << " ms: fresh since 1 ms";
  }
  latch.Step(Fresh(21));
  EXPECT_FALSE(latch.latched());
}

TEST(CommandPathLatch, AGapInTheFreshCommandsRestartsTheRecovery) {
  CommandPathLatch latch(20 * kMs);
  latch.Step({.now_ns = 0,
              .door_mode_fresh = true,
              .law = msg::LAW_MOTION_CONTROL,
              .command_stale = true});
  for (int t = 1; t <= 15; ++t) latch.Step(Fresh(t));
  latch.Step({.now_ns = 16 * kMs, .door_mode_fresh = true, .law = msg::LAW_MOTION_CONTROL});
  for (int t = 17; t <= 36; ++t) latch.Step(Fresh(t));
  EXPECT_TRUE(latch.latched()) << "fresh since 17 ms, 19 ms so far";
  latch.Step(Fresh(37));
  EXPECT_FALSE(latch.latched());
}

TEST(CommandPathLatch, LostDoorModeLatchesAndCommandsAloneDoNotClearIt) {
  CommandPathLatch latch(20 * kMs);
  latch.Step({.now_ns = 0, .door_mode_lost = true, .command_fresh = true});
  ASSERT_TRUE(latch.source_lost());
  for (int t = 1; t < 100; ++t)
    latch.Step({.now_ns = t * kMs, .door_mode_lost = true, .command_fresh = true});
  EXPECT_TRUE(latch.latched()) << "without a fresh door mode there is no recovery";
}

TEST(CommandPathLatch, AFreshDoorModeWithoutALawClearsEveryLossAtOnce) {
  CommandPathLatch latch(20 * kMs);
  latch.Step({.now_ns = 0, .door_mode_lost = true});
  latch.Step({.now_ns = kMs,
              .door_mode_fresh = true,
              .law = msg::LAW_MOTION_CONTROL,
              .command_stale = true});
  ASSERT_TRUE(latch.source_lost() && latch.command_stale());
  latch.Step({.now_ns = 2 * kMs, .door_mode_fresh = true, .law = msg::LAW_NONE});
  EXPECT_FALSE(latch.latched());
}

TEST(CommandPathLatch, ResetForgetsTheLatchButKeepsTheRecoveryTime) {
  CommandPathLatch latch(5 * kMs);
  latch.Step({.now_ns = 0, .door_mode_lost = true});
  latch.Reset();
  EXPECT_FALSE(latch.latched());
  latch.Step({.now_ns = kMs,
              .door_mode_fresh = true,
              .law = msg::LAW_MOTION_CONTROL,
              .command_stale = true});
  for (int t = 2; t <= 6; ++t) latch.Step(Fresh(t));
  EXPECT_TRUE(latch.latched());
  latch.Step(Fresh(7));
  EXPECT_FALSE(latch.latched());
}

}  // namespace
}  // namespace activedoor::gate
