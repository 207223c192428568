// MeasureRuntime: the same sample, rate and QoS as MeasureRawFastDds, but through the component
// runtime: a publishing component on a real-time executor in a child process, a receiving
// component in this one, both over the Fast DDS binding with its defaults (shared memory on).
// The receiver's callback runs where LoopDeliveryTransport puts it: on the Fast DDS thread when
// the component is free (the usual case here), else after a hand-over to the loop.
#include <atomic>
#include <thread>

#include "activedoor/msg/actuator.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/runtime/realtime_loop.h"
#include "latency_common.h"

namespace activedoor::bench {
namespace {

constexpr const char* kTopic = "bench_runtime_actuator_command";

class CommandSender final : public runtime::Component {
 public:
  explicit CommandSender(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  void Tick() {
    command_.torque({1.5});
    (void)out_.Publish(command_);  // stamps header.stamp_ns from the loop's steady clock
  }
  runtime::Output<msg::ActuatorCommand> out_{*this, kTopic, "control"};
  runtime::Timer tick_{*this, "tick", kPublishPeriod, [this] { Tick(); }};
  msg::ActuatorCommand command_;
};

class CommandReceiver final : public runtime::Component {
 public:
  CommandReceiver(runtime::ComponentContext c, std::vector<double>& latencies_us, int wanted)
      : Component(std::move(c)), latencies_us_(latencies_us), wanted_(wanted) {}
  std::atomic<bool> done{false};

 private:
  void OnCommand(const msg::ActuatorCommand& command) {
    const double us = static_cast<double>(Now().count() -
                                          static_cast<std::int64_t>(command.header().stamp_ns())) /
                      1e3;
    if (++seen_ <= kWarmupSamples) return;
    if (static_cast<int>(latencies_us_.size()) < wanted_) latencies_us_.push_back(us);
    if (static_cast<int>(latencies_us_.size()) == wanted_) done = true;
  }
  runtime::Input<msg::ActuatorCommand> in_{*this, kTopic, "control",
                                           [this](const msg::ActuatorCommand& c) { OnCommand(c); }};
  std::vector<double>& latencies_us_;
  int wanted_;
  int seen_ = 0;
};

}  // namespace

int RunRuntimePublisher(int samples, int domain) {
  auto transport = runtime::CreateFastDdsTransport({domain, "bench_runtime_pub"});
  if (!transport) return 1;
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, runtime::QosTable::Defaults(), "bench_pub");
  if (!executor.Add(std::make_unique<CommandSender>(executor.MakeContext("sender", "bench")))) {
    return 1;
  }
  if (!executor.ActivateAll()) return 1;
  // Enough for discovery, the warm-up and the measured samples; the parent stops us earlier.
  loop.Run(kPublishPeriod * (2 * (samples + kWarmupSamples)) + std::chrono::seconds(5));
  executor.ShutdownAll();
  return 0;
}

LatencyStats MeasureRuntime(int samples, int domain, std::vector<double>* latencies_out) {
  std::vector<double> latencies_us;
  latencies_us.reserve(static_cast<std::size_t>(samples));
  auto transport = runtime::CreateFastDdsTransport({domain, "bench_runtime_sub"});
  if (!transport) return {};
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, runtime::QosTable::Defaults(), "bench_sub");
  auto receiver = std::make_unique<CommandReceiver>(executor.MakeContext("receiver", "bench"),
                                                    latencies_us, samples);
  CommandReceiver& r = *receiver;
  if (!executor.Add(std::move(receiver)) || !executor.ActivateAll()) return {};
  std::thread loop_thread([&loop] { loop.Run(); });
  ChildProcess publisher =
      ChildProcess::SpawnSelf({"--role", "runtime-pub", "--samples", std::to_string(samples),
                               "--domain", std::to_string(domain)});
  const auto give_up = std::chrono::steady_clock::now() +
                       kPublishPeriod * (2 * (samples + kWarmupSamples)) + std::chrono::seconds(5);
  while (!r.done && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  loop.Stop();
  loop_thread.join();
  executor.DeactivateAll();  // no callback touches latencies_us after this
  executor.ShutdownAll();
  if (latencies_out != nullptr) {
    latencies_out->insert(latencies_out->end(), latencies_us.begin(), latencies_us.end());
  }
  return Summarize(latencies_us);
}

}  // namespace activedoor::bench
