// The bandwidth study's knee: the fastest approach speed that keeps a fraction of the slowest
// speed's area, with every slower speed's too.

#include <gtest/gtest.h>

#include <cmath>

#include "study/bandwidth_study.h"

namespace rg {
namespace {

TEST(KneeSpeed, IsTheFastestSpeedThatKeepsTheFractionOfTheSlowestsArea) {
  EXPECT_EQ(knee_speed({{0.25, 1000}, {0.5, 950}, {1.0, 890}, {2.0, 400}}, 0.9), 0.5);
  EXPECT_EQ(knee_speed({{0.25, 1000}, {0.5, 1000}, {1.0, 1000}}, 0.9), 1.0);
  // a line that drops below and comes back has its knee before the drop
  EXPECT_EQ(knee_speed({{0.25, 1000}, {0.5, 500}, {1.0, 1000}}, 0.9), 0.25);
  EXPECT_TRUE(std::isnan(knee_speed({}, 0.9)));
}

}  // namespace
}  // namespace rg
