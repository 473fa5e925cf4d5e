#include "sim/rate_schedule.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

int ticks_in(double hz, double dt, int steps) {
  RateSchedule r(hz, dt);
  int n = 0;
  for (int s = 0; s < steps; ++s) n += r.due(s) ? 1 : 0;
  return n;
}

TEST(RateSchedule, TicksAtTheRequestedRateOverLongRuns) {
  // 10 s at 1 kHz physics
  EXPECT_EQ(ticks_in(1000, 0.001, 10000), 10000);
  EXPECT_EQ(ticks_in(500, 0.001, 10000), 5000);
  EXPECT_EQ(ticks_in(200, 0.001, 10000), 2000);
  EXPECT_EQ(ticks_in(300, 0.001, 10000), 3000);  // non-integer period: no drift
  EXPECT_EQ(ticks_in(30, 0.001, 10000), 300);
}

TEST(RateSchedule, TickRunsOnFirstStepAtOrAfterItsTime) {
  RateSchedule r(300, 0.001);
  EXPECT_TRUE(r.due(0));
  EXPECT_EQ(r.next_step(), 4);  // 3.33 ms -> step 4
  EXPECT_FALSE(r.due(3));
  EXPECT_TRUE(r.due(4));
  EXPECT_EQ(r.next_step(), 7);  // 6.67 ms
}

}  // namespace
}  // namespace rg
