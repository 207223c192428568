#include "activedoor/hal/latency_histogram.h"

#include <gtest/gtest.h>

namespace activedoor::hal {
namespace {

TEST(LatencyHistogram, QuantilesAreBinEdgesCappedByTheLargestAge) {
  LatencyHistogram h;
  // 98 ages of 1.05 ms, one of 3.05 ms, one of 250 ms (beyond the last bin).
  for (int i = 0; i < 98; ++i) h.Add(1'050'000);
  h.Add(3'050'000);
  h.Add(250'000'000);
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.Quantile(0.5), 1'100'000);    // the 50th age lies in the bin [1.0, 1.1) ms
  EXPECT_EQ(h.Quantile(0.99), 3'100'000);   // the 99th: [3.0, 3.1) ms
  EXPECT_EQ(h.Quantile(1.0), 250'000'000);  // the last bin reports the true largest age
  EXPECT_EQ(h.max(), 250'000'000);
  EXPECT_EQ(h.Summary(), "100 commands, median 1.1 ms, p99 3.1 ms, max 250.0 ms");
}

TEST(LatencyHistogram, EmptyAndNegativeAges) {
  LatencyHistogram h;
  EXPECT_EQ(h.Quantile(0.5), 0);
  EXPECT_EQ(h.Summary(), "no commands");
  h.Add(-5);  // a command stamped after its arrival (clock skew) counts as age 0
  EXPECT_EQ(h.Quantile(0.5), 0);
  EXPECT_EQ(h.max(), 0);
}

}  // namespace
}  // namespace activedoor::hal
