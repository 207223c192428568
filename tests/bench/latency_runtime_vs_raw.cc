// One-way latency of a small control sample between two processes at 1 kHz: through the
// component runtime (Fast DDS binding) beside raw Fast DDS with the same type and QoS, in the
// same run, both with same-host delivery on (Fast DDS's shared-memory transport, the runtime's
// default). The same QoS includes the binding's liveliness, manual by topic (see
// fastdds_transport.h); raw Fast DDS with automatic liveliness runs beside them to show what
// that choice costs in Fast DDS itself. The paths alternate in rounds, so load from elsewhere
// on the host falls on all alike. Prints median, p99 and max in µs over all rounds and the
// ratios runtime/raw (same QoS) and manual/automatic liveliness (raw).
//   latency_runtime_vs_raw [--samples N] [--rounds R] [--domain D]
// `--role pub|runtime-pub` are the child processes it starts.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "latency_common.h"

namespace {
// As FastDdsOptions::shared_memory: the raw pair is configured like the runtime's participants.
constexpr bool kSharedMemory = true;
}  // namespace

int main(int argc, char** argv) {
  using namespace activedoor::bench;
  int samples = 5000;
  int rounds = 5;
  int domain = 72;
  std::string role;
  Liveliness liveliness = Liveliness::kAutomatic;  // of a raw publisher child
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--samples")
      samples = std::atoi(argv[i + 1]);
    else if (arg == "--rounds")
      rounds = std::atoi(argv[i + 1]);
    else if (arg == "--domain")
      domain = std::atoi(argv[i + 1]);
    else if (arg == "--role")
      role = argv[i + 1];
    else if (arg == "--liveliness")
      liveliness = std::string(argv[i + 1]) == "manual" ? Liveliness::kManualByTopic
                                                        : Liveliness::kAutomatic;
    else {
      std::cerr << "usage: " << argv[0] << " [--samples N] [--rounds R] [--domain D]\n";
      return 2;
    }
  }
  if (samples < 1 || rounds < 1 || domain < 0 || domain > 231) {
    std::cerr << "--samples and --rounds must be >= 1 and --domain 0..231\n";
    return 2;
  }
  // The raw pair uses `domain`, the runtime pair `domain + 1`, so they cannot hear each other.
  if (role == "pub") return RunRawFastDdsPublisher(samples, domain, kSharedMemory, liveliness);
  if (role == "runtime-pub") return RunRuntimePublisher(samples, domain);

  const int per_round = std::max(1, samples / rounds);
  std::vector<double> raw_us, raw_automatic_us, runtime_us;
  for (int r = 0; r < rounds; ++r) {
    MeasureRawFastDds(per_round, domain, kSharedMemory, &raw_us, Liveliness::kManualByTopic);
    MeasureRuntime(per_round, domain + 1, &runtime_us);
    MeasureRawFastDds(per_round, domain, kSharedMemory, &raw_automatic_us);
  }
  const int asked = per_round * rounds;
  const LatencyStats raw = Summarize(raw_us);
  const LatencyStats runtime = Summarize(runtime_us);
  const LatencyStats raw_automatic = Summarize(raw_automatic_us);
  PrintStats(std::cout, "raw fastdds", asked, raw);
  PrintStats(std::cout, "runtime", asked, runtime);
  PrintStats(std::cout, "raw, automatic liveliness", asked, raw_automatic);
  if (raw.received == 0 || runtime.received == 0 || raw_automatic.received == 0) return 1;
  const auto ratios = [](const char* label, const LatencyStats& a, const LatencyStats& b) {
    std::cout << label << ": median " << a.median_us / b.median_us << ", p99 "
              << a.p99_us / b.p99_us << ", max " << a.max_us / b.max_us << "\n";
  };
  ratios("ratio runtime/raw", runtime, raw);
  ratios("ratio manual/automatic liveliness (raw)", raw, raw_automatic);
  return 0;
}
