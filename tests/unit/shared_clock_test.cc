// The pieces of the shared simulated clock that decide what a process delivers when: the
// loop's instant and the discovery barrier. The protocol between real processes is tested by
// the hil scenario tests (tests/scenarios/hil_scenario.sh).
#include "activedoor/runtime/shared_clock.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "activedoor/runtime/clock_sync.h"

namespace activedoor::runtime {
namespace {

using std::chrono::milliseconds;

TEST(SharedClockLoop, AnInstantDeliversOnlyWhatWasWrittenBeforeIt) {
  SharedClockLoop loop;
  std::vector<std::string> log;
  loop.PostDelivery("b_topic", Time(milliseconds(1)), [&] { log.push_back("b@1"); });
  loop.PostDelivery("a_topic", Time(milliseconds(1)), [&] { log.push_back("a@1"); });
  // Written at instant 2 by a process that got its tick first: not before instant 3.
  loop.PostDelivery("a_topic", Time(milliseconds(2)), [&] { log.push_back("a@2"); });
  loop.PostClockMessage([] {});
  ASSERT_TRUE(loop.NextClockMessage(milliseconds(0)));

  loop.ScheduleAt(Time(milliseconds(2)), [&] { log.push_back("timer@2"); });
  loop.RunInstant(Time(milliseconds(2)));
  // Sorted by topic, then the instant's timers.
  EXPECT_EQ(log, (std::vector<std::string>{"a@1", "b@1", "timer@2"}));

  log.clear();
  loop.RunInstant(Time(milliseconds(3)));
  EXPECT_EQ(log, (std::vector<std::string>{"a@2"}));
}

TEST(SharedClockLoop, DeliveriesAfterTheClockMessageWaitForTheNextOne) {
  SharedClockLoop loop;
  std::vector<std::string> log;
  loop.PostClockMessage([&] { log.push_back("tick"); });
  loop.PostDelivery("x", Time::min(), [&] { log.push_back("late"); });
  ASSERT_TRUE(loop.NextClockMessage(milliseconds(0)));
  loop.RunInstant(Time(milliseconds(1)));
  EXPECT_EQ(log, (std::vector<std::string>{"tick"}));
  EXPECT_FALSE(loop.NextClockMessage(milliseconds(0)));  // no clock message: time-out
  loop.RunInstant(Time(milliseconds(2)));
  EXPECT_EQ(log, (std::vector<std::string>{"tick", "late"}));
}

TEST(SharedClockLoop, TheClockNeverGoesBack) {
  SharedClockLoop loop;
  loop.RunInstant(Time(milliseconds(5)));
  loop.RunInstant(Time(milliseconds(3)));
  EXPECT_EQ(loop.clock().Now(), Time(milliseconds(5)));
  EXPECT_FALSE(loop.next_due().has_value());
  loop.ScheduleAt(Time(milliseconds(1)), [] {});  // in the past: due now
  EXPECT_EQ(loop.next_due(), Time(milliseconds(5)));
}

EndpointMatch Endpoint(std::string topic, bool reader, int matched,
                       Reliability r = Reliability::kReliable) {
  return {std::move(topic), reader, r, Durability::kVolatile, matched};
}

TEST(UnmatchedEndpoints, CountsEveryCompatiblePeerOfTheOtherKind) {
  // One writer of sensor_frame, readers in two processes.
  std::vector<EndpointMatch> all = {Endpoint("sensor_frame", false, 2),
                                    Endpoint("sensor_frame", true, 1),
                                    Endpoint("sensor_frame", true, 1)};
  EXPECT_TRUE(UnmatchedEndpoints(all).empty());
  all[2].matched = 0;  // the second reader has not discovered the writer yet
  EXPECT_EQ(UnmatchedEndpoints(all),
            (std::vector<std::string>{"sensor_frame (reader, 0 of 1 matched)"}));
}

TEST(UnmatchedEndpoints, AnIncompatiblePairIsNotExpectedToMatch) {
  // A reliable reader never matches a best-effort writer (DDS request vs offered).
  const std::vector<EndpointMatch> all = {Endpoint("door_mode", false, 0, Reliability::kBestEffort),
                                          Endpoint("door_mode", true, 0, Reliability::kReliable)};
  EXPECT_TRUE(UnmatchedEndpoints(all).empty());
}

}  // namespace
}  // namespace activedoor::runtime
