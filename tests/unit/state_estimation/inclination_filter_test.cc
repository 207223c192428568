// InclinationFilter: first reading as it is, then a first-order low-pass on the stamps.
#include "activedoor/state_estimation/inclination_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace activedoor::state_estimation {
namespace {

TEST(InclinationFilter, TakesTheFirstReadingThenLowPassesWithItsTimeConstant) {
  InclinationFilter filter(0.5);
  EXPECT_FALSE(filter.has_value());
  filter.Update(0, {.pitch = 0.01, .roll = 0.0});
  ASSERT_TRUE(filter.has_value());
  EXPECT_DOUBLE_EQ(filter.value().pitch, 0.01);
  // A step of the roll to 0.1 rad, held at 1 kHz for one time constant: 63 %.
  for (int ms = 1; ms <= 500; ++ms) filter.Update(ms * 1'000'000LL, {.pitch = 0.01, .roll = 0.1});
  EXPECT_NEAR(filter.value().roll, 0.1 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(filter.value().pitch, 0.01, 1e-12);
}

TEST(InclinationFilter, IgnoresNonFiniteReadingsAndRepeatedStamps) {
  InclinationFilter filter(0.5);
  filter.Update(1'000'000, {.pitch = std::numeric_limits<double>::quiet_NaN(), .roll = 0.0});
  EXPECT_FALSE(filter.has_value());
  filter.Update(1'000'000, {.pitch = 0.02, .roll = 0.03});
  filter.Update(1'000'000, {.pitch = 0.5, .roll = 0.5});
  EXPECT_DOUBLE_EQ(filter.value().pitch, 0.02);
  EXPECT_DOUBLE_EQ(filter.value().roll, 0.03);
  filter.Reset();
  EXPECT_FALSE(filter.has_value());
}

}  // namespace
}  // namespace activedoor::state_estimation
