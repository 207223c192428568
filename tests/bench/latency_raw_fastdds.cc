// One-way latency of raw Fast DDS between two processes at 1 kHz (see latency_common.h).
//   latency_raw_fastdds [--samples N] [--domain D] [--shm]
// prints median, p99 and max in microseconds over UDPv4 loopback (the runtime on a shared clock)
// and, with --shm, over the shared-memory transport as well. `--role pub` is the child it starts.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "latency_common.h"

int main(int argc, char** argv) {
  namespace bench = activedoor::bench;
  int samples = 5000;
  int domain = 70;
  bool publisher = false, shm = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--samples" && has_value) {
      samples = std::atoi(argv[++i]);
    } else if (arg == "--domain" && has_value) {
      domain = std::atoi(argv[++i]);
    } else if (arg == "--role" && has_value && std::string(argv[i + 1]) == "pub") {
      publisher = true;
      ++i;
    } else if (arg == "--shm") {
      shm = true;
    } else {
      std::fprintf(stderr, "usage: %s [--samples N] [--domain D] [--shm]\n", argv[0]);
      return 2;
    }
  }
  if (samples < 1 || domain < 0 || domain > 232) {
    std::fprintf(stderr, "--samples must be >= 1 and --domain 0..232\n");
    return 2;
  }
  if (publisher) return bench::RunRawFastDdsPublisher(samples, domain, shm);

  const bench::LatencyStats udp = bench::MeasureRawFastDds(samples, domain, false);
  bench::PrintStats(std::cout, "raw fastdds udp", samples, udp);
  if (shm) {
    const bench::LatencyStats mem = bench::MeasureRawFastDds(samples, domain, true);
    bench::PrintStats(std::cout, "raw fastdds shm", samples, mem);
    if (udp.median_us > 0) {
      std::printf("shm/udp median ratio: %.2f\n", mem.median_us / udp.median_us);
    }
  }
  return udp.received > 0 ? 0 : 1;
}
