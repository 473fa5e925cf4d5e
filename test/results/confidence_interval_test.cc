// The intervals of the success-probability study against textbook values.

#include "results/confidence_interval.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rg {
namespace {

TEST(ConfidenceInterval, WilsonMatchesTheTextbook) {
  // Wilson (1927) score interval, z = 1.96: 0/10, 5/10, 10/10
  EXPECT_NEAR(wilson_interval(0, 10).lo, 0.0, 1e-12);
  EXPECT_NEAR(wilson_interval(0, 10).hi, 0.2775, 1e-4);
  EXPECT_NEAR(wilson_interval(5, 10).lo, 0.2366, 1e-4);
  EXPECT_NEAR(wilson_interval(5, 10).hi, 0.7634, 1e-4);
  EXPECT_NEAR(wilson_interval(10, 10).lo, 0.7225, 1e-4);
  EXPECT_NEAR(wilson_interval(10, 10).hi, 1.0, 1e-12);
  EXPECT_EQ(wilson_interval(0, 0).lo, 0.0);
  EXPECT_EQ(wilson_interval(0, 0).hi, 1.0);
}

TEST(ConfidenceInterval, StudentTOfAMean) {
  // 1, 2, 3: mean 2, sd 1, t(0.975, 2) = 4.303 -> 2 +- 4.303 / sqrt(3)
  const Interval i = mean_interval({1.0, 2.0, 3.0});
  EXPECT_NEAR(i.lo, 2.0 - 4.303 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(i.hi, 2.0 + 4.303 / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(mean_interval({5.0}).lo, 5.0);
  EXPECT_EQ(mean_interval({5.0}).hi, 5.0);
}

}  // namespace
}  // namespace rg
