// DoorLockModel on its own: the speed window decides main latch, pre-latch or slam; release
// and cinch take their time; a locked lock ignores Release.
#include "activedoor/sim/ecus/door_lock_model.h"

#include <gtest/gtest.h>

namespace activedoor::sim::ecus {
namespace {

using devices::LatchPosition;
using devices::LockRequestCode;
constexpr std::int64_t kMs = 1'000'000;

// Catches the door at `speed` at t = 10 ms.
DoorLockModel CaughtAt(double speed, const DoorLockParams& params = {}) {
  DoorLockModel lock(params);
  lock.Step(0, LockRequestCode::kNone, false, speed);
  lock.Step(10 * kMs, LockRequestCode::kNone, true, speed);
  return lock;
}

TEST(DoorLockModel, ParamsAreValidated) {
  EXPECT_TRUE(DoorLockParams{}.Validate());
  EXPECT_FALSE((DoorLockParams{.min_latch_speed = 0.5, .max_latch_speed = 0.4}.Validate()));
  EXPECT_FALSE((DoorLockParams{.min_latch_speed = -0.1}.Validate()));
}

TEST(DoorLockModel, ClosingInsideTheWindowEngagesTheMainLatch) {
  DoorLockModel lock = CaughtAt(0.3);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
  ASSERT_TRUE(lock.last_latch());
  EXPECT_EQ(lock.last_latch()->outcome, LatchOutcome::kMainLatch);
  EXPECT_DOUBLE_EQ(lock.last_latch()->speed, 0.3);
  EXPECT_EQ(lock.last_latch()->t_ns, 10 * kMs);
  EXPECT_EQ(lock.slams(), 0u);
}

TEST(DoorLockModel, WindowEdgesAreInside) {
  EXPECT_EQ(CaughtAt(0.1).latch(), LatchPosition::kMainLatch);
  EXPECT_EQ(CaughtAt(0.6).slams(), 0u);
}

TEST(DoorLockModel, TooSlowEngagesOnlyThePreLatch) {
  DoorLockModel lock = CaughtAt(0.05);
  EXPECT_EQ(lock.latch(), LatchPosition::kPreLatch);
  EXPECT_EQ(lock.last_latch()->outcome, LatchOutcome::kPreLatch);
}

TEST(DoorLockModel, TooFastIsASlam) {
  DoorLockModel lock = CaughtAt(0.9);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
  EXPECT_EQ(lock.last_latch()->outcome, LatchOutcome::kSlam);
  EXPECT_EQ(lock.slams(), 1u);
}

TEST(DoorLockModel, WindowFollowsItsParameters) {
  const DoorLockParams narrow{.min_latch_speed = 0.35, .max_latch_speed = 0.4};
  EXPECT_EQ(CaughtAt(0.3, narrow).latch(), LatchPosition::kPreLatch);
  EXPECT_EQ(CaughtAt(0.45, narrow).slams(), 1u);
}

TEST(DoorLockModel, ReleaseTakesTheReleaseTimeThenUnlatchesThePlant) {
  DoorLockModel lock(DoorLockParams{.release_time_ns = 80 * kMs}, /*initially_latched=*/true);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
  EXPECT_FALSE(lock.Step(0, LockRequestCode::kRelease, true, 0.0).unlatch);
  EXPECT_EQ(lock.latch(), LatchPosition::kReleasing);
  EXPECT_FALSE(lock.Step(79 * kMs, LockRequestCode::kRelease, true, 0.0).unlatch);
  EXPECT_EQ(lock.latch(), LatchPosition::kReleasing);
  EXPECT_TRUE(lock.Step(80 * kMs, LockRequestCode::kRelease, true, 0.0).unlatch);
  EXPECT_EQ(lock.latch(), LatchPosition::kOpen);
  EXPECT_FALSE(lock.last_latch()) << "a start in the latch is no catch";
}

TEST(DoorLockModel, CinchPullsAPreLatchedDoorIntoTheMainLatch) {
  DoorLockModel lock = CaughtAt(0.05, DoorLockParams{.cinch_time_ns = 800 * kMs});
  lock.Step(20 * kMs, LockRequestCode::kCinch, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kCinching);
  lock.Step(819 * kMs, LockRequestCode::kCinch, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kCinching);
  lock.Step(820 * kMs, LockRequestCode::kNone, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
}

TEST(DoorLockModel, CinchOfAMainLatchedDoorChangesNothing) {
  DoorLockModel lock = CaughtAt(0.3);
  lock.Step(20 * kMs, LockRequestCode::kCinch, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
}

TEST(DoorLockModel, LockedLockIgnoresReleaseUntilUnlocked) {
  DoorLockModel lock({}, /*initially_latched=*/true);
  lock.Step(0, LockRequestCode::kLock, true, 0.0);
  EXPECT_TRUE(lock.locked());
  lock.Step(1 * kMs, LockRequestCode::kRelease, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kMainLatch);
  lock.Step(2 * kMs, LockRequestCode::kUnlock, true, 0.0);
  lock.Step(3 * kMs, LockRequestCode::kRelease, true, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kReleasing);
}

TEST(DoorLockModel, DoorThePlantNoLongerHoldsIsOpen) {
  DoorLockModel lock = CaughtAt(0.3);
  lock.Step(20 * kMs, LockRequestCode::kNone, false, 0.0);
  EXPECT_EQ(lock.latch(), LatchPosition::kOpen);
}

}  // namespace
}  // namespace activedoor::sim::ecus
