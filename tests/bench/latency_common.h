// One-way latency between two processes on one host, and the plumbing to measure it: the bench
// re-executes itself as the publishing process, which stamps header.stamp_ns from the steady
// clock (CLOCK_MONOTONIC, one epoch for every process of a host) right before it writes; the
// measuring process takes `now - stamp_ns` as soon as it takes the sample.
//
// To compare another path in the same run (e.g. through the runtime), add a Measure...() and a
// Run...Publisher() pair next to the raw one, dispatch its role in main() and print the ratio.
#pragma once

#include <chrono>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace activedoor::bench {

struct LatencyStats {
  double median_us = 0;
  double p99_us = 0;
  double max_us = 0;
  int received = 0;  // samples that arrived (best effort may drop some)
};

// Summarises latencies in microseconds (reorders the vector).
LatencyStats Summarize(std::vector<double>& latencies_us);
void PrintStats(std::ostream& out, std::string_view label, int samples, const LatencyStats& s);

// This executable started again with `args`; killed and reaped when destroyed.
class ChildProcess {
 public:
  static ChildProcess SpawnSelf(const std::vector<std::string>& args);
  ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_) { other.pid_ = -1; }
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() noexcept;

  bool started() const { return pid_ > 0; }
  // Waits up to `timeout` for the exit; returns the exit code, or -1 if it did not exit in time
  // (it is then killed) or died from a signal.
  int Wait(std::chrono::milliseconds timeout);

 private:
  explicit ChildProcess(int pid) : pid_(pid) {}
  int pid_;
};

// Sleeps to absolute deadlines `period` apart on CLOCK_MONOTONIC, so the rate does not drift.
class RatePacer {
 public:
  explicit RatePacer(std::chrono::nanoseconds period);
  void Wait();

 private:
  std::chrono::nanoseconds period_;
  std::chrono::steady_clock::time_point next_;
};

// The publisher sends this many samples first, which the receiver ignores (discovery, caches).
constexpr int kWarmupSamples = 200;
constexpr std::chrono::milliseconds kPublishPeriod{1};  // 1 kHz

// Raw Fast DDS, no runtime: an ActuatorCommand with the "control" QoS (best effort, keep last 1,
// deadline 20 ms, 500 ms liveliness lease) over UDPv4 loopback only, or over Fast DDS's
// shared-memory transport beside UDPv4, as the runtime's default. Liveliness is automatic, or
// manual by topic (asserted by every write) as the runtime's binding sets it. This process
// reads; a child started as `<self> --role pub --domain D --samples N [--shm]
// [--liveliness manual]` writes at 1 kHz.
enum class Liveliness { kAutomatic, kManualByTopic };
LatencyStats MeasureRawFastDds(int samples, int domain, bool shared_memory = false,
                               std::vector<double>* latencies_out = nullptr,
                               Liveliness liveliness = Liveliness::kAutomatic);
// The same through the component runtime (runtime_latency.cc); the child is `--role runtime-pub`.
LatencyStats MeasureRuntime(int samples, int domain, std::vector<double>* latencies_out = nullptr);
int RunRuntimePublisher(int samples, int domain);
// The child's side of MeasureRawFastDds; returns its exit code.
int RunRawFastDdsPublisher(int samples, int domain, bool shared_memory = false,
                           Liveliness liveliness = Liveliness::kAutomatic);

}  // namespace activedoor::bench
