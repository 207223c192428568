// The runtime over Fast DDS between real processes: an `activedoor launch` child publishes,
// components in this test process receive; a SIGKILLed publisher is detected and reported.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <thread>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/health.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/realtime_loop.h"
#include "child_process.h"
#include "test_components.h"

namespace activedoor::testing {
namespace {

// Runs a real-time executor on a thread of its own for the test's lifetime.
class RealtimeWorld {
 public:
  explicit RealtimeWorld(int domain)
      : transport_(runtime::CreateFastDdsTransport({domain, "integration_test"})) {
    if (!transport_) throw std::runtime_error(transport_.message());
    executor_ = std::make_unique<runtime::Executor>(loop_, **transport_,
                                                    runtime::QosTable::Defaults(), "test_ecu");
  }
  ~RealtimeWorld() {
    loop_.Stop();
    if (thread_.joinable()) thread_.join();
    executor_->ShutdownAll();
  }
  template <class C>
  C& Add(const std::string& name) {
    auto c = std::make_unique<C>(executor_->MakeContext(name, "front_left"));
    C& ref = *c;
    runtime::Status s = executor_->Add(std::move(c));
    if (!s) throw std::runtime_error(s.message());
    if (!(s = ref.Activate())) throw std::runtime_error(s.message());
    return ref;
  }
  void Start() {
    thread_ = std::thread([this] { loop_.Run(); });
  }
  std::thread::id loop_thread() const { return thread_.get_id(); }
  // Polls `done`, which must only read thread-safe state (atomics, Component::health()).
  template <class F>
  bool WaitFor(F done, std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return done();
  }
  void Stop() {
    loop_.Stop();
    if (thread_.joinable()) thread_.join();
    executor_->DeactivateAll();
  }

 private:
  runtime::RealtimeLoop loop_;
  runtime::Expected<std::unique_ptr<runtime::Transport>> transport_;
  std::unique_ptr<runtime::Executor> executor_;
  std::thread thread_;
};

class HealthProbe final : public runtime::Component {
 public:
  explicit HealthProbe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::mutex mutex;
  std::vector<msg::ComponentHealth> seen;

 private:
  runtime::Input<msg::ComponentHealth> in_{*this, "component_health", "diagnostics",
                                           [this](const msg::ComponentHealth& h) {
                                             std::lock_guard lock(mutex);
                                             seen.push_back(h);
                                           }};
};

// Counts the door estimates of the demo control ECU: proof that it is up and writing.
class EstimateProbe final : public runtime::Component {
 public:
  explicit EstimateProbe(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::atomic<int> received{0};

 private:
  runtime::Input<msg::DoorEstimate> in_{*this, "door_estimate", "control",
                                        [this](const msg::DoorEstimate&) { ++received; }};
};

std::vector<std::string> LaunchEcu(const std::string& deployment, int domain, const char* seconds) {
  return {ACTIVEDOOR_CLI,
          "launch",
          ACTIVEDOOR_SOURCE_DIR "/deployment/" + deployment,
          "--domain",
          std::to_string(domain),
          "--duration",
          seconds};
}

std::vector<std::string> LaunchSensorEcu(int domain, const char* seconds) {
  return LaunchEcu("demo_sensor_ecu.yaml", domain, seconds);
}

TEST(RuntimeOverFastDds, SamplesFromAnotherProcessArriveInOrderWithTheirStamps) {
  RealtimeWorld world(51);
  auto& listener = world.Add<Listener>("listener");
  ChildProcess sensor_ecu(LaunchSensorEcu(51, "4"));
  ASSERT_TRUE(sensor_ecu.started());
  world.Start();
  // 100 Hz for 4 s, minus discovery time.
  ASSERT_TRUE(sensor_ecu.Wait() == 0);
  world.Stop();
  const auto& frames = listener.received;
  ASSERT_GT(frames.size(), 200u);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GT(frames[i].header().sequence_number(), frames[i - 1].header().sequence_number());
    EXPECT_GT(frames[i].header().stamp_ns(), frames[i - 1].header().stamp_ns());
  }
  EXPECT_EQ(frames.back().header().door(), "front_left");
  ASSERT_EQ(frames.back().joint_angle().size(), 1u);
  EXPECT_LE(frames.back().joint_angle()[0], 1.2 + 0.01);  // the deployment's amplitude
}

TEST(RuntimeOverFastDds, KilledPublisherIsReportedAsDeadlineMissAndLostWriterInHealth) {
  RealtimeWorld world(52);
  auto& listener = world.Add<Listener>("listener");
  auto& probe = world.Add<HealthProbe>("probe");
  ChildProcess sensor_ecu(LaunchSensorEcu(52, "60"));
  world.Start();
  ASSERT_TRUE(
      world.WaitFor([&] { return listener.received_count > 10; }, std::chrono::seconds(10)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(listener.health().liveliness_lost, 0u);
  sensor_ecu.Signal(SIGKILL);
  sensor_ecu.Wait();
  // Lease 500 ms, deadline 20 ms; health is published within a second of a change.
  ASSERT_TRUE(world.WaitFor([&] { return listener.health().liveliness_lost > 0; },
                            std::chrono::seconds(5)));
  EXPECT_GT(listener.health().deadline_misses, 0u);
  ASSERT_TRUE(world.WaitFor(
      [&] {
        std::lock_guard lock(probe.mutex);
        for (const auto& h : probe.seen) {
          if (h.component_name() == "listener" && h.liveliness_losses() > 0 &&
              h.deadline_misses() > 0) {
            return true;
          }
        }
        return false;
      },
      std::chrono::seconds(3)));
  world.Stop();
  EXPECT_GE(listener.writer_lost_callbacks, 1);
  EXPECT_GE(listener.deadline_callbacks, 1);
}

// A door runs several ECUs. With one of them SIGKILLed and the others alive, the readers of the
// dead ECU's topics must see its writers lost within the control profile's liveliness lease
// (500 ms), not only when Fast DDS drops the whole participant (its lease was 20 s), and count
// the loss on component_health. Domain 170.
TEST(RuntimeOverFastDds, KilledEcuIsReportedLostWithinTheLeaseWhileAnotherEcuLivesOn) {
  RealtimeWorld world(170);
  auto& listener = world.Add<Listener>("listener");
  auto& estimates = world.Add<EstimateProbe>("estimates");
  auto& probe = world.Add<HealthProbe>("probe");
  ChildProcess sensor_ecu(LaunchEcu("demo_sensor_ecu.yaml", 170, "60"));
  ChildProcess control_ecu(LaunchEcu("demo_control_ecu.yaml", 170, "60"));
  ASSERT_TRUE(sensor_ecu.started() && control_ecu.started());
  world.Start();
  ASSERT_TRUE(world.WaitFor([&] { return listener.received_count > 10 && estimates.received > 10; },
                            std::chrono::seconds(15)));
  ASSERT_EQ(listener.health().liveliness_lost, 0u);

  sensor_ecu.Signal(SIGKILL);
  sensor_ecu.Wait();
  const auto killed_at = std::chrono::steady_clock::now();
  // Lease 500 ms plus the reader's polling here and a loaded machine's scheduling: 10 s is a
  // generous bound, and still half the 20 s after which Fast DDS drops a silent participant by
  // default, so only the liveliness lease can make it.
  const bool noticed = world.WaitFor([&] { return listener.health().liveliness_lost > 0; },
                                     std::chrono::seconds(10));
  const auto after = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::steady_clock::now() - killed_at);
  std::printf("SIGKILLed ECU noticed after %lld ms (control lease 500 ms)\n",
              static_cast<long long>(after.count()));
  RecordProperty("writer_lost_after_ms", static_cast<int>(after.count()));
  ASSERT_TRUE(noticed) << "no liveliness loss within 10 s of the SIGKILL";
  EXPECT_EQ(listener.health().liveliness_lost, 1u);
  // component_health is published once a second.
  EXPECT_TRUE(world.WaitFor(
      [&] {
        std::lock_guard lock(probe.mutex);
        for (const auto& h : probe.seen) {
          if (h.component_name() == "listener" && h.liveliness_losses() == 1) return true;
        }
        return false;
      },
      std::chrono::seconds(3)));
  world.Stop();
  EXPECT_EQ(listener.writer_lost_callbacks, 1);
}

// Two components of one process on one Fast DDS transport, intraprocess delivery on: the pinger's
// timer publishes a ping under the pinger's mutex; Fast DDS hands it to the ponger's reader
// inside that write, on the same thread; the ponger answers with a pong under its own mutex,
// which reaches the pinger's reader inside that write. Had a reader callback taken its
// component's mutex there, the pinger's thread would wait for the mutex it holds. The executor
// posts every callback to the loop instead, so the exchange goes on and every callback runs on
// the loop thread. Domain 53.
// The threads a component's callbacks ran on.
class ThreadLog {
 public:
  void Record() {
    std::lock_guard lock(mutex_);
    threads_.insert(std::this_thread::get_id());
  }
  std::set<std::thread::id> threads() const {
    std::lock_guard lock(mutex_);
    return threads_;
  }

 private:
  mutable std::mutex mutex_;
  std::set<std::thread::id> threads_;
};

class Pinger final : public runtime::Component {
 public:
  explicit Pinger(runtime::ComponentContext c) : Component(std::move(c)) {}
  std::atomic<int> pongs{0};
  ThreadLog callback_threads;

 private:
  void Tick() {
    callback_threads.Record();
    ping_.torque({static_cast<double>(pings_sent_++)});
    (void)out_.Publish(ping_);
  }
  void OnPong(const msg::ActuatorCommand&) {
    callback_threads.Record();
    ++pongs;
  }
  runtime::Output<msg::ActuatorCommand> out_{*this, "intraprocess_ping", "command"};
  runtime::Input<msg::ActuatorCommand> in_{*this, "intraprocess_pong", "command",
                                           [this](const msg::ActuatorCommand& c) { OnPong(c); }};
  runtime::Timer tick_{*this, "tick", std::chrono::milliseconds(2), [this] { Tick(); }};
  msg::ActuatorCommand ping_;
  int pings_sent_ = 0;
};

class Ponger final : public runtime::Component {
 public:
  explicit Ponger(runtime::ComponentContext c) : Component(std::move(c)) {}
  ThreadLog callback_threads;

 private:
  void OnPing(const msg::ActuatorCommand& ping) {
    callback_threads.Record();
    pong_.torque(ping.torque());
    (void)out_.Publish(pong_);
  }
  runtime::Input<msg::ActuatorCommand> in_{*this, "intraprocess_ping", "command",
                                           [this](const msg::ActuatorCommand& c) { OnPing(c); }};
  runtime::Output<msg::ActuatorCommand> out_{*this, "intraprocess_pong", "command"};
  msg::ActuatorCommand pong_;
};

TEST(RuntimeOverFastDds, TwoComponentsOfOneProcessExchangeSamplesIntraprocessWithoutDeadlock) {
  RealtimeWorld world(53);
  auto& pinger = world.Add<Pinger>("pinger");
  auto& ponger = world.Add<Ponger>("ponger");
  world.Start();
  const std::thread::id loop_thread = world.loop_thread();
  // 500 pings a second; 200 answers take well under a second once the readers matched, and the
  // in-process match takes no network discovery. 20 s only tells a stuck exchange.
  if (!world.WaitFor([&] { return pinger.pongs > 200; }, std::chrono::seconds(20))) {
    // A deadlocked loop thread would also hang the world's teardown: report and leave now.
    std::printf("FAILED: %d pongs in 20 s: the ping-pong between two components is stuck\n",
                pinger.pongs.load());
    std::fflush(stdout);
    std::_Exit(1);
  }
  world.Stop();
  const std::set<std::thread::id> only_the_loop{loop_thread};
  EXPECT_EQ(pinger.callback_threads.threads(), only_the_loop);
  EXPECT_EQ(ponger.callback_threads.threads(), only_the_loop);
}

}  // namespace
}  // namespace activedoor::testing
