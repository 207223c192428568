// Where a reader callback runs when the transport calls it on its own threads: at once on the
// calling thread when the component is free and nothing of the reader is queued, on the loop
// otherwise, and in the order the samples came either way.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "test_components.h"

namespace activedoor::testing {
namespace {

// A transport that calls its readers' listeners on whatever thread calls Deliver or Write, as
// Fast DDS does on its receive threads and, for a reader of the same process, inside Write.
class CallingThreadTransport final : public runtime::Transport {
 public:
  std::string_view name() const override { return "calling-thread"; }
  runtime::Expected<std::unique_ptr<runtime::WriterPort>> CreateWriter(
      const runtime::TopicSpec& spec) override {
    return std::unique_ptr<runtime::WriterPort>(std::make_unique<Writer>(*this, spec.topic));
  }
  runtime::Expected<std::unique_ptr<runtime::ReaderPort>> CreateReader(
      const runtime::TopicSpec& spec, runtime::ReaderListener& listener) override {
    readers_.push_back({spec.topic, &listener});
    return std::make_unique<runtime::ReaderPort>();
  }
  bool calls_listeners_on_own_threads() const override { return true; }

  void Deliver(const std::string& topic, const void* sample) {
    for (const auto& [t, listener] : readers_) {
      if (t == topic) listener->OnSampleAt(sample, runtime::Time{0});
    }
  }

 private:
  struct Writer final : runtime::WriterPort {
    Writer(CallingThreadTransport& t, std::string name) : transport(t), topic(std::move(name)) {}
    runtime::Status Write(const void* sample) override {
      transport.Deliver(topic, sample);
      return {};
    }
    CallingThreadTransport& transport;
    std::string topic;
  };
  std::vector<std::pair<std::string, runtime::ReaderListener*>> readers_;
};

struct World {
  runtime::LockstepLoop loop;
  CallingThreadTransport transport;
  runtime::Executor executor{loop, transport, runtime::QosTable::Defaults(), "test_ecu"};

  template <class C>
  C& Add(const std::string& name) {
    auto c = std::make_unique<C>(executor.MakeContext(name, "front_left"));
    C& ref = *c;
    if (runtime::Status s = executor.Add(std::move(c), {}); !s)
      throw std::runtime_error(s.message());
    if (runtime::Status s = ref.Activate(); !s) throw std::runtime_error(s.message());
    return ref;
  }
};

msg::SensorFrame Frame(double angle) {
  msg::SensorFrame f;
  f.header().door("front_left");
  f.joint_angle({angle});
  return f;
}

std::vector<double> Angles(const Listener& l) {
  std::vector<double> angles;
  for (const auto& f : l.received) angles.push_back(f.joint_angle()[0]);
  return angles;
}

TEST(LoopDelivery, SampleFromAThreadHoldingNoComponentRunsAtOnce) {
  World w;
  auto& listener = w.Add<Listener>("listener");
  const msg::SensorFrame f = Frame(0.5);
  std::thread([&] { w.transport.Deliver("sensor_frame", &f); }).join();
  EXPECT_EQ(Angles(listener), std::vector<double>{0.5});  // the loop has not run
}

// Blocks its first callback until released, so the test can deliver while it is busy.
class BlockingListener final : public runtime::Component {
 public:
  explicit BlockingListener(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::vector<double> angles;
  // False if the first sample never came in (the wait is bounded so that a broken delivery
  // fails the test instead of hanging it; a working one enters at once).
  bool WaitUntilInside() {
    std::unique_lock lock(m_);
    return cv_.wait_for(lock, std::chrono::seconds(30), [&] { return inside_; });
  }
  void Release() {
    std::lock_guard lock(m_);
    released_ = true;
    cv_.notify_all();
  }

 private:
  void Take(const msg::SensorFrame& f) {
    angles.push_back(f.joint_angle()[0]);
    std::unique_lock lock(m_);
    inside_ = true;
    cv_.notify_all();
    cv_.wait(lock, [&] { return released_; });
  }
  runtime::Input<msg::SensorFrame> in_{*this, "sensor_frame", "control",
                                       [this](const msg::SensorFrame& f) { Take(f); }};
  std::mutex m_;
  std::condition_variable cv_;
  bool inside_ = false;
  bool released_ = false;
};

TEST(LoopDelivery, SampleForABusyComponentGoesToTheLoopAndLaterOnesQueueBehindIt) {
  World w;
  auto& listener = w.Add<BlockingListener>("listener");
  const msg::SensorFrame first = Frame(1), second = Frame(2), third = Frame(3);
  std::thread busy([&] { w.transport.Deliver("sensor_frame", &first); });
  const bool entered = listener.WaitUntilInside();
  if (!entered) {
    busy.join();
    FAIL() << "the first sample did not run on the delivering thread";
  }
  w.transport.Deliver("sensor_frame", &second);  // the component's mutex is taken: posted
  listener.Release();
  busy.join();
  w.transport.Deliver("sensor_frame", &third);  // free now, but `second` still waits: posted
  EXPECT_EQ(listener.angles, std::vector<double>{1});
  w.loop.RunFor(1ms);
  EXPECT_EQ(listener.angles, (std::vector<double>{1, 2, 3}));
}

// Publishes in its timer and records, for the listener beside it, whether the timer was running.
class TickingTalker final : public runtime::Component {
 public:
  explicit TickingTalker(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::atomic<bool> in_tick{false};

 private:
  void Tick() {
    in_tick = true;
    msg::SensorFrame f = Frame(7);
    (void)out_.Publish(f);
    in_tick = false;
  }
  runtime::Output<msg::SensorFrame> out_{*this, "sensor_frame", "control"};
  runtime::Timer tick_{*this, "tick", 10ms, [this] { Tick(); }};
};

class WitnessListener final : public runtime::Component {
 public:
  explicit WitnessListener(runtime::ComponentContext c) : Component(std::move(c)) {}
  const TickingTalker* talker = nullptr;
  int samples = 0;
  int samples_inside_the_talkers_tick = 0;

 private:
  runtime::Input<msg::SensorFrame> in_{*this, "sensor_frame", "control",
                                       [this](const msg::SensorFrame&) {
                                         ++samples;
                                         if (talker->in_tick) ++samples_inside_the_talkers_tick;
                                       }};
};

TEST(LoopDelivery, WriteInsideAComponentCallbackNeverEntersAnotherComponent) {
  World w;
  auto& talker = w.Add<TickingTalker>("talker");
  auto& listener = w.Add<WitnessListener>("listener");
  listener.talker = &talker;
  w.loop.RunFor(100ms);
  EXPECT_EQ(listener.samples, 10);
  EXPECT_EQ(listener.samples_inside_the_talkers_tick, 0);
}

}  // namespace
}  // namespace activedoor::testing
