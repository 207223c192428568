// The rate limit on rejected-frame log lines: first at once, then once per interval, counted.
#include "activedoor/hal/reject_log.h"

#include <gtest/gtest.h>

namespace activedoor::hal {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(RejectLog, FirstRejectionOfACauseIsLoggedAtOnce) {
  RejectLog log(1000 * kMs);
  auto line = log.Note("Fast: undecodable", "raw 65535", 0);
  ASSERT_TRUE(line);
  EXPECT_EQ(*line, "Fast: undecodable: raw 65535");
  EXPECT_TRUE(log.Note("Fast: wrong length", "12 bytes", 1)) << "another cause has its own limit";
}

TEST(RejectLog, LaterRejectionsAreCountedIntoOneLinePerInterval) {
  RejectLog log(1000 * kMs);
  ASSERT_TRUE(log.Note("k", "first", 0));
  int logged = 0;
  for (int i = 1; i < 1000; ++i) logged += log.Note("k", "d", i * kMs) ? 1 : 0;
  EXPECT_EQ(logged, 0);
  auto line = log.Note("k", "last", 1000 * kMs);
  ASSERT_TRUE(line);
  EXPECT_EQ(*line, "k: last (1000 frames rejected for this cause in the last 1.0 s)");
  EXPECT_EQ(log.total("k"), 1001u);
}

TEST(RejectLog, FlushReportsACountHeldBackWhenTheBadFramesStop) {
  RejectLog log(1000 * kMs);
  ASSERT_TRUE(log.Note("k", "a", 0));
  EXPECT_FALSE(log.Note("k", "b", 10 * kMs));
  EXPECT_FALSE(log.Note("k", "c", 20 * kMs));
  EXPECT_TRUE(log.Flush(999 * kMs).empty());
  const auto lines = log.Flush(1000 * kMs);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "k: c (2 frames rejected for this cause in the last 1.0 s)");
  EXPECT_TRUE(log.Flush(5000 * kMs).empty()) << "nothing new since";
}

}  // namespace
}  // namespace activedoor::hal
