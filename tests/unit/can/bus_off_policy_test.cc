#include "activedoor/can/bus_off_policy.h"

#include <gtest/gtest.h>

#include "activedoor/can/controller_restart.h"

namespace activedoor::can {
namespace {

constexpr std::int64_t kMs = 1'000'000;

BusOffPolicyConfig Config() {
  BusOffPolicyConfig config;
  config.max_attempts = 3;
  config.initial_backoff_ns = 10 * kMs;
  config.max_backoff_ns = 25 * kMs;
  config.stable_after_ns = 1000 * kMs;
  return config;
}

TEST(BusOffPolicyTest, StartsOnTheBusAndNeverRetriesUnprompted) {
  BusOffPolicy policy(Config());
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kBusOn);
  EXPECT_TRUE(policy.may_transmit());
  EXPECT_FALSE(policy.ShouldRetry(1'000 * kMs));
}

TEST(BusOffPolicyTest, RetryComesOnlyAfterTheBackoffAndOnlyOnce) {
  BusOffPolicy policy(Config());
  policy.OnBusOff(100 * kMs);
  EXPECT_FALSE(policy.may_transmit());
  EXPECT_FALSE(policy.ShouldRetry(109 * kMs));
  EXPECT_TRUE(policy.ShouldRetry(110 * kMs));
  EXPECT_FALSE(policy.ShouldRetry(110 * kMs));
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kRestarting);
  policy.OnRestarted(111 * kMs);
  EXPECT_TRUE(policy.may_transmit());
  EXPECT_EQ(policy.attempts(), 1);
}

TEST(BusOffPolicyTest, BackoffDoublesUpToTheMaximum) {
  BusOffPolicy policy(Config());
  std::int64_t now = 0;
  const std::int64_t expected[] = {10 * kMs, 20 * kMs, 25 * kMs};
  for (std::int64_t backoff : expected) {
    policy.OnBusOff(now);
    EXPECT_EQ(policy.retry_due_ns() - now, backoff);
    now = policy.retry_due_ns();
    ASSERT_TRUE(policy.ShouldRetry(now));
    policy.OnRestarted(now);
  }
}

TEST(BusOffPolicyTest, GivesUpAfterMaxAttemptsOfRepeatedBusOff) {
  BusOffPolicy policy(Config());
  std::int64_t now = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    policy.OnBusOff(now);
    now = policy.retry_due_ns();
    ASSERT_TRUE(policy.ShouldRetry(now));
    policy.OnRestarted(now);
    now += kMs;
  }
  policy.OnBusOff(now);
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kGaveUp);
  EXPECT_FALSE(policy.ShouldRetry(now + 10'000 * kMs));
  policy.OnRestarted(now);  // a late report changes nothing
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kGaveUp);
}

TEST(BusOffPolicyTest, StableOperationResetsTheAttemptCount) {
  BusOffPolicy policy(Config());
  std::int64_t now = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    policy.OnBusOff(now);
    now = policy.retry_due_ns();
    ASSERT_TRUE(policy.ShouldRetry(now));
    policy.OnRestarted(now);
  }
  now += 1000 * kMs;  // a full stable period on the bus
  policy.OnBusOff(now);
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kWaiting);
  EXPECT_EQ(policy.retry_due_ns() - now, 10 * kMs);
}

TEST(BusOffPolicyTest, UnconfirmedRestartLeadsToTheNextAttemptThenGivesUp) {
  BusOffPolicy policy(Config());
  policy.OnBusOff(0);
  ASSERT_TRUE(policy.ShouldRetry(10 * kMs));
  EXPECT_FALSE(policy.ShouldRetry(29 * kMs));  // confirmation deadline: +20 ms
  EXPECT_TRUE(policy.ShouldRetry(30 * kMs));
  EXPECT_TRUE(policy.ShouldRetry(55 * kMs));
  EXPECT_EQ(policy.attempts(), 3);
  EXPECT_FALSE(policy.ShouldRetry(1000 * kMs));
  EXPECT_EQ(policy.state(), BusOffPolicy::State::kGaveUp);
}

TEST(BusOffPolicyTest, RepeatedReportOfOneBusOffDoesNotRestartTheBackoff) {
  BusOffPolicy policy(Config());
  policy.OnBusOff(0);
  policy.OnBusOff(5 * kMs);
  EXPECT_EQ(policy.retry_due_ns(), 10 * kMs);
}

TEST(ControllerRestartTest, UnknownInterfaceIsAnErrorNamingIt) {
  // The netlink path itself needs CAP_NET_ADMIN and a real controller (hil); the error path
  // runs anywhere.
  Status s = RestartController("nosuchcan7");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("restart of CAN controller 'nosuchcan7': no such interface"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace activedoor::can
