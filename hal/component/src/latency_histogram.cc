#include "activedoor/hal/latency_histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace activedoor::hal {

void LatencyHistogram::Add(std::int64_t age_ns) {
  age_ns = std::max<std::int64_t>(age_ns, 0);
  const auto bin = static_cast<std::size_t>(std::min<std::int64_t>(age_ns / kBinNs, kBins - 1));
  ++bins_[bin];
  ++count_;
  max_ = std::max(max_, age_ns);
}

std::int64_t LatencyHistogram::Quantile(double q) const {
  if (count_ == 0) return 0;
  const auto rank =
      static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[static_cast<std::size_t>(i)];
    if (seen < std::max<std::uint64_t>(rank, 1)) continue;
    return i == kBins - 1 ? max_ : std::min((i + 1) * kBinNs, max_);  // the last bin is open
  }
  return max_;
}

std::string LatencyHistogram::Summary() const {
  if (count_ == 0) return "no commands";
  char text[160];
  std::snprintf(text, sizeof text, "%llu commands, median %.1f ms, p99 %.1f ms, max %.1f ms",
                static_cast<unsigned long long>(count_), static_cast<double>(Quantile(0.5)) * 1e-6,
                static_cast<double>(Quantile(0.99)) * 1e-6, static_cast<double>(max_) * 1e-6);
  return text;
}

}  // namespace activedoor::hal
