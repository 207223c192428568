// Latency of the door's collision loop over DDS: a door_estimate sample to the collision_state
// it causes. This process plays the state estimator (door_estimate at 1 kHz, stamped from the
// steady clock, the door sweeping 0 .. 1 rad) and reads collision_state; a child process runs
// perception.collision (period 0: one check per estimate) beside an obstacle source that
// publishes four ultrasonic echoes every 20 ms, as the hal does — both over the Fast DDS
// binding with its defaults, each process its own participant. collision_state carries the
// stamp of the estimate it used, so `now - door_estimate_stamp_ns` is the whole loop: two DDS
// hops, the hand-over to each loop thread, the merge and the check. In the same run the plain
// runtime one-way hop (runtime_latency.cc) gives the baseline; the ratio loop / (2 hops) shows
// what the check adds. Prints median, p99, max in µs; asserts nothing.
//   collision_loop_latency [--samples N] [--domain D]
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "activedoor/collision/collision_component.h"
#include "activedoor/msg/collision_state.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/runtime/realtime_loop.h"
#include "latency_common.h"

namespace activedoor::bench {
namespace {

using namespace std::chrono_literals;

class EstimateSender final : public runtime::Component {
 public:
  explicit EstimateSender(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  void Tick() {
    // A slow sweep, so the check sees the door at changing angles (1 rad per 4 s and back).
    const double t = 1e-3 * static_cast<double>(ticks_++);
    estimate_.position({0.5 - 0.5 * std::cos(0.785 * t)});
    estimate_.velocity({0.39 * std::sin(0.785 * t)});
    estimate_.acceleration({0.0});
    estimate_.valid(true);
    (void)out_.Publish(estimate_);  // stamps header.stamp_ns from the loop's steady clock
  }
  runtime::Output<msg::DoorEstimate> out_{*this, "door_estimate", "control"};
  runtime::Timer tick_{*this, "tick", kPublishPeriod, [this] { Tick(); }};
  msg::DoorEstimate estimate_;
  int ticks_ = 0;
};

class StateReceiver final : public runtime::Component {
 public:
  StateReceiver(runtime::ComponentContext c, std::vector<double>& latencies_us, int wanted)
      : Component(std::move(c)), latencies_us_(latencies_us), wanted_(wanted) {}
  std::atomic<bool> done{false};
  std::atomic<int> unknown{0};

 private:
  void OnState(const msg::CollisionState& s) {
    if (!s.obstacles_known()) {
      ++unknown;  // before the first obstacle set: not the check's path
      return;
    }
    const double us =
        static_cast<double>(Now().count() - static_cast<std::int64_t>(s.door_estimate_stamp_ns())) /
        1e3;
    if (++seen_ <= kWarmupSamples) return;
    if (static_cast<int>(latencies_us_.size()) < wanted_) latencies_us_.push_back(us);
    if (static_cast<int>(latencies_us_.size()) == wanted_) done = true;
  }
  runtime::Input<msg::CollisionState> in_{*this, "collision_state", "control",
                                          [this](const msg::CollisionState& s) { OnState(s); }};
  std::vector<double>& latencies_us_;
  int wanted_;
  int seen_ = 0;
};

// Four echoes as the hal places them in front of the door's sensors (a wall ~0.6 m outboard).
class EchoSource final : public runtime::Component {
 public:
  explicit EchoSource(runtime::ComponentContext c) : Component(std::move(c)) {
    for (std::uint32_t i = 0; i < 4; ++i) {
      msg::Obstacle o;
      o.id(i + 1);
      o.shape(msg::SHAPE_SPHERE);
      o.pose().position().x(1.0 + 0.3 * i);
      o.pose().position().y(-1.5);
      o.pose().position().z(-0.2);
      o.pose().orientation().w(1.0);
      o.size().x(0.15);
      o.confidence(1.0F);
      o.source(msg::SOURCE_ULTRASONIC);
      set_.obstacles().push_back(o);
    }
  }

 private:
  runtime::Output<msg::ObstacleSet> out_{*this, "obstacle_set", "control"};
  runtime::Timer tick_{*this, "tick", 20ms, [this] { (void)out_.Publish(set_); }};
  msg::ObstacleSet set_;
};

constexpr const char* kDoor = "front_left";

int RunCollisionEcu(int samples, int domain) {
  auto transport = runtime::CreateFastDdsTransport({domain, "bench_collision_ecu"});
  if (!transport) return 1;
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, runtime::QosTable::Defaults(), "bench_ecu");
  if (!executor.Add(
          std::make_unique<collision::CollisionComponent>(executor.MakeContext("collision", kDoor)),
          {{"period", "0"}}) ||
      !executor.Add(std::make_unique<EchoSource>(executor.MakeContext("echoes", kDoor))) ||
      !executor.ActivateAll()) {
    return 1;
  }
  loop.Run(kPublishPeriod * (2 * (samples + kWarmupSamples)) + std::chrono::seconds(5));
  executor.ShutdownAll();
  return 0;
}

LatencyStats MeasureLoop(int samples, int domain, int& unknown) {
  std::vector<double> latencies_us;
  latencies_us.reserve(static_cast<std::size_t>(samples));
  auto transport = runtime::CreateFastDdsTransport({domain, "bench_collision_rig"});
  if (!transport) return {};
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, runtime::QosTable::Defaults(), "bench_rig");
  auto receiver = std::make_unique<StateReceiver>(executor.MakeContext("receiver", kDoor),
                                                  latencies_us, samples);
  StateReceiver& r = *receiver;
  if (!executor.Add(std::make_unique<EstimateSender>(executor.MakeContext("sender", kDoor))) ||
      !executor.Add(std::move(receiver)) || !executor.ActivateAll()) {
    return {};
  }
  std::thread loop_thread([&loop] { loop.Run(); });
  ChildProcess ecu = ChildProcess::SpawnSelf(
      {"--role", "ecu", "--samples", std::to_string(samples), "--domain", std::to_string(domain)});
  const auto give_up = std::chrono::steady_clock::now() +
                       kPublishPeriod * (2 * (samples + kWarmupSamples)) + std::chrono::seconds(5);
  while (!r.done && std::chrono::steady_clock::now() < give_up) std::this_thread::sleep_for(50ms);
  loop.Stop();
  loop_thread.join();
  executor.DeactivateAll();
  executor.ShutdownAll();
  unknown = r.unknown;
  return Summarize(latencies_us);
}

}  // namespace
}  // namespace activedoor::bench

int main(int argc, char** argv) {
  using namespace activedoor::bench;
  int samples = 3000;
  int domain = 86;
  std::string role;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--samples")
      samples = std::atoi(argv[i + 1]);
    else if (arg == "--domain")
      domain = std::atoi(argv[i + 1]);
    else if (arg == "--role")
      role = argv[i + 1];
    else {
      std::cerr << "usage: " << argv[0] << " [--samples N] [--domain D]\n";
      return 2;
    }
  }
  if (samples < 1 || domain < 0 || domain > 231) {
    std::cerr << "--samples must be >= 1 and --domain 0..231\n";
    return 2;
  }
  // The loop uses `domain`, the plain hop `domain + 1`.
  if (role == "ecu") return RunCollisionEcu(samples, domain);
  if (role == "runtime-pub") return RunRuntimePublisher(samples, domain);

  int unknown = 0;
  const LatencyStats loop = MeasureLoop(samples, domain, unknown);
  const LatencyStats hop = MeasureRuntime(samples, domain + 1);
  PrintStats(std::cout, "estimate->state", samples, loop);
  PrintStats(std::cout, "runtime hop", samples, hop);
  std::cout << "(" << unknown << " collision_state samples before the first obstacle set)\n";
  if (loop.received == 0 || hop.received == 0) return 1;
  std::cout << "ratio loop/(2 hops): median " << loop.median_us / (2 * hop.median_us) << ", p99 "
            << loop.p99_us / (2 * hop.p99_us) << "\n";
  return 0;
}
