// How old the actuator commands are when they reach the gate: from the sensor frame a command
// answers (its input stamp) to its arrival at the hal. Kept in 0.1 ms bins up to 100 ms, so an
// ECU running for hours needs no more memory than for seconds; the hal logs the summary when it
// stops, and the HIL rig (tools/run-hil-rig) reports it.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace activedoor::hal {

class LatencyHistogram {
 public:
  static constexpr std::int64_t kBinNs = 100'000;
  static constexpr int kBins = 1000;  // the last one holds 100 ms and more

  void Add(std::int64_t age_ns);
  std::uint64_t count() const { return count_; }
  // The upper edge of the bin that holds the q-quantile (0 < q <= 1); 0 when empty.
  std::int64_t Quantile(double q) const;
  std::int64_t max() const { return max_; }
  // "N commands, median 1.2 ms, p99 3.4 ms, max 5.6 ms" (or "no commands").
  std::string Summary() const;

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ = 0;
};

}  // namespace activedoor::hal
