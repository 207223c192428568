// The lock-step binding: delivery, time, QoS matching, deadline and liveliness, determinism.
#include <gtest/gtest.h>

#include <iomanip>
#include <sstream>

#include "activedoor/msg/health.h"
#include "activedoor/msg/introspection.h"
#include "test_components.h"

namespace activedoor::testing {
namespace {

// The default QoS with the control profile's deadline set to `deadline`.
runtime::QosTable QosWithControlDeadline(runtime::Duration deadline) {
  runtime::QosTable qos = runtime::QosTable::Defaults();
  runtime::QosProfile control = *qos.Find("control");
  control.deadline = deadline;
  qos.Set(control);
  return qos;
}

TEST(Lockstep, TimerTicksOncePerPeriodOfSimulatedTime) {
  LockstepWorld w;
  auto& talker = w.Add<Talker>("talker", {{"period_ms", "10"}});
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(1s);
  EXPECT_EQ(talker.ticks, 100);  // first tick one period after activation, last at t = 1 s
  EXPECT_EQ(w.loop.clock().Now(), runtime::Time(1s));
}

TEST(Lockstep, SamplesArriveStampedWithDoorTimeAndSequence) {
  LockstepWorld w;
  w.Add<Talker>("talker", {{"period_ms", "5"}});
  auto& listener = w.Add<Listener>("listener");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(100ms);
  ASSERT_EQ(listener.received.size(), 20u);
  for (std::size_t i = 0; i < listener.received.size(); ++i) {
    const auto& h = listener.received[i].header();
    EXPECT_EQ(h.door(), "front_left");
    EXPECT_EQ(h.sequence_number(), i + 1);
    EXPECT_EQ(h.stamp_ns(), (i + 1) * 5'000'000ull);
  }
}

TEST(Lockstep, BestEffortWriterDoesNotReachReliableReader) {
  LockstepWorld w;
  w.Add<Talker>("talker", {}, 1, "control");                       // best effort
  auto& listener = w.Add<Listener>("listener", {}, 1, "command");  // reliable
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(100ms);
  EXPECT_TRUE(listener.received.empty());
}

TEST(Lockstep, TransientLocalReaderJoiningLateGetsTheLastSample) {
  LockstepWorld w;
  auto& talker = w.Add<Talker>("talker", {{"period_ms", "10"}}, 1, "state");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(35ms);
  ASSERT_EQ(talker.ticks, 3);
  ASSERT_TRUE(talker.Deactivate());
  auto& listener = w.Add<Listener>("late", {}, 1, "state");
  ASSERT_TRUE(listener.Activate());
  w.loop.RunFor(1ms);
  ASSERT_EQ(listener.received.size(), 1u);  // the state profile keeps the last one
  EXPECT_EQ(listener.received[0].header().sequence_number(), 3u);
}

TEST(Lockstep, DeadlineMissIsReportedToComponentAndCountedInHealth) {
  LockstepWorld w(QosWithControlDeadline(30ms));
  auto& talker = w.Add<Talker>("talker", {{"period_ms", "10"}});
  auto& listener = w.Add<Listener>("listener");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(100ms);
  EXPECT_EQ(listener.deadline_callbacks, 0);
  ASSERT_TRUE(talker.Deactivate());  // last sample at t = 100 ms
  w.loop.RunFor(100ms);              // silent: misses at 130, 160, 190 ms
  EXPECT_EQ(listener.deadline_callbacks, 3);
  EXPECT_EQ(listener.health().deadline_misses, 3u);
  EXPECT_EQ(listener.input().deadline_misses(), 3u);
}

TEST(Lockstep, SilencedWriterIsReportedLostAfterItsLease) {
  LockstepWorld w;
  w.Add<Talker>("talker");
  auto& listener = w.Add<Listener>("listener");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(50ms);
  EXPECT_EQ(listener.input().alive_writers(), 1);
  w.transport.Silence("test_ecu/talker");
  const auto lease = runtime::QosTable::Defaults().Find("control")->liveliness_lease;
  w.loop.RunFor(lease - 1ms);
  EXPECT_EQ(listener.writer_lost_callbacks, 0);
  w.loop.RunFor(2ms);
  EXPECT_EQ(listener.writer_lost_callbacks, 1);
  EXPECT_EQ(listener.input().alive_writers(), 0);
  EXPECT_EQ(listener.health().liveliness_lost, 1u);
}

TEST(Lockstep, LastWriterLeavingIsReportedAsInputLostButNotAsLostLiveliness) {
  LockstepWorld w;
  auto& talker = w.Add<Talker>("talker");
  auto& listener = w.Add<Listener>("listener");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(50ms);
  talker.Shutdown();  // leaves in good order: its writer is deleted
  w.loop.RunFor(1ms);
  EXPECT_EQ(listener.writer_lost_callbacks, 1);
  EXPECT_EQ(listener.input().alive_writers(), 0);
  EXPECT_EQ(listener.health().liveliness_lost, 0u);
}

// A sample whose sequence exceeds its IDL bound would be dropped by a peer: it is refused.
class Oversize final : public runtime::Component {
 public:
  explicit Oversize(runtime::ComponentContext c) : Component(std::move(c)) {}
  runtime::Status PublishJoints(std::size_t n) {
    std::lock_guard lock(mutex_for_test_);
    msg::SensorFrame f;
    f.joint_angle(std::vector<double>(n, 0.1));
    return out_.Publish(f);
  }

 private:
  std::mutex mutex_for_test_;
  runtime::Output<msg::SensorFrame> out_{*this, "sensor_frame", "control"};
};

TEST(Lockstep, SampleBeyondItsIdlBoundIsRefusedWithTheField) {
  LockstepWorld w;
  auto& c = w.Add<Oversize>("oversize");
  auto& listener = w.Add<Listener>("listener");
  ASSERT_TRUE(w.executor.ActivateAll());
  EXPECT_TRUE(c.PublishJoints(8));
  runtime::Status s = c.PublishJoints(9);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("joint_angle"), std::string::npos) << s.message();
  w.loop.RunFor(1ms);
  EXPECT_EQ(listener.received.size(), 1u);
}

// The health topic carries the counters a component accumulated.
class HealthProbe final : public runtime::Component {
 public:
  explicit HealthProbe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::vector<msg::ComponentHealth> seen;

 private:
  runtime::Input<msg::ComponentHealth> in_{
      *this, "component_health", "diagnostics",
      [this](const msg::ComponentHealth& h) { seen.push_back(h); }};
};

TEST(Lockstep, HealthIsPublishedEverySecondWithLifecycleAndDeadlineMisses) {
  LockstepWorld w(QosWithControlDeadline(40ms));
  auto& talker = w.Add<Talker>("talker");
  w.Add<Listener>("listener");
  auto& probe = w.Add<HealthProbe>("probe");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(500ms);
  ASSERT_TRUE(talker.Deactivate());
  w.loop.RunFor(1600ms);  // t = 2.1 s; the last sample came at 0.5 s, misses every 40 ms after
  const msg::ComponentHealth* last = nullptr;
  for (const auto& h : probe.seen) {
    if (h.component_name() == "listener") last = &h;
  }
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->lifecycle(), msg::LIFECYCLE_ACTIVE);
  EXPECT_EQ(last->heartbeat(), 3u);         // t = 0, 1, 2 s
  EXPECT_EQ(last->deadline_misses(), 37u);  // 0.54, 0.58 .. 1.98 s: seen by the report at 2 s
}

// Counts an event every 300 ms of its tick, as a state machine counts its safe-state entries.
class EventCounter final : public runtime::Component {
 public:
  explicit EventCounter(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  std::uint64_t trips_ = 0;
  runtime::Timer tick_{*this, "tick", 300ms, [this] { SetEventCount("trips", ++trips_); }};
};

TEST(Lockstep, AnEventCountReachesTheHealthTopicAtOnceWhenItChanges) {
  LockstepWorld w;
  auto& counter = w.Add<EventCounter>("counter");
  auto& probe = w.Add<HealthProbe>("probe");
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(650ms);  // ticks at 300 and 600 ms; the periodic report comes only at 1 s
  std::vector<std::pair<std::int64_t, std::uint64_t>> counts;  // (stamp ms, trips)
  for (const auto& h : probe.seen) {
    if (h.component_name() != "counter" || h.events().empty()) continue;
    ASSERT_EQ(h.events().size(), 1u);
    EXPECT_EQ(h.events()[0].name(), "trips");
    counts.emplace_back(static_cast<std::int64_t>(h.header().stamp_ns() / 1000000),
                        h.events()[0].count());
  }
  const std::vector<std::pair<std::int64_t, std::uint64_t>> expected{{300, 1}, {600, 2}};
  EXPECT_EQ(counts, expected);
  ASSERT_EQ(counter.event_counts().size(), 1u);
  EXPECT_EQ(counter.event_counts()[0].count, 2u);
}

TEST(Lockstep, ASampleForAnotherDoorIsIgnoredAndCountedOnTheHealthTopicAtOnce) {
  LockstepWorld w;
  auto& listener = w.Add<Listener>("listener");  // serves front_left
  auto& probe = w.Add<HealthProbe>("probe");
  w.door = "front_right";
  w.Add<Talker>("foreign", {{"period_ms", "10"}});
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(1005ms);  // foreign samples at 10, 20, ... 1000 ms; periodic report at 1 s
  EXPECT_TRUE(listener.received.empty());
  EXPECT_EQ(listener.input().latest(), nullptr);
  std::vector<std::pair<std::int64_t, std::uint64_t>> counts;  // (stamp ms, foreign samples)
  for (const auto& h : probe.seen) {
    if (h.component_name() != "listener" || h.events().empty()) continue;
    ASSERT_EQ(h.events()[0].name(), "foreign_door_samples");
    counts.emplace_back(static_cast<std::int64_t>(h.header().stamp_ns() / 1000000),
                        h.events()[0].count());
  }
  // At once for the first, then with the periodic report (which at 1 s runs before the
  // sample of 1000 ms is delivered): a foreign writer does not flood the health topic.
  const std::vector<std::pair<std::int64_t, std::uint64_t>> expected{{10, 1}, {1000, 99}};
  EXPECT_EQ(counts, expected);
}

TEST(Lockstep, AnotherDoorsSamplesDoNotHideTheSilenceOfThisDoorsWriter) {
  LockstepWorld w(QosWithControlDeadline(30ms));
  auto& own = w.Add<Talker>("own", {{"period_ms", "10"}});
  auto& listener = w.Add<Listener>("listener");
  w.door = "front_right";
  w.Add<Talker>("foreign", {{"period_ms", "10"}});
  ASSERT_TRUE(w.executor.ActivateAll());
  w.loop.RunFor(100ms);
  EXPECT_EQ(listener.deadline_callbacks, 0);
  ASSERT_TRUE(own.Deactivate());  // last sample of front_left at t = 100 ms
  w.loop.RunFor(100ms);           // front_right goes on; front_left misses at 130, 160, 190 ms
  EXPECT_EQ(listener.deadline_callbacks, 3);
  ASSERT_EQ(listener.received.size(), 10u);
  for (const auto& f : listener.received) EXPECT_EQ(f.header().door(), "front_left");
}

// Runs talker + listener for 2 s and returns every received sample as text with doubles in
// hexadecimal, so equal text means bit-identical values.
std::string RunAndRecord(std::uint64_t seed) {
  LockstepWorld w;
  w.Add<Talker>("talker", {{"period_ms", "1"}}, seed);
  auto& listener = w.Add<Listener>("listener");
  if (!w.executor.ActivateAll()) return "activation failed";
  w.loop.RunFor(2s);
  std::ostringstream text;
  text << std::hexfloat;
  for (const auto& f : listener.received) msg::Print(text, f, 0);
  return text.str();
}

TEST(Lockstep, SameSeedGivesBitIdenticalOutputs) {
  const std::string first = RunAndRecord(7);
  const std::string second = RunAndRecord(7);
  ASSERT_GT(first.size(), 2000u * 10);  // 2000 samples were recorded
  EXPECT_EQ(first, second);
  EXPECT_NE(first, RunAndRecord(8));  // and the seed does matter
}

}  // namespace
}  // namespace activedoor::testing
