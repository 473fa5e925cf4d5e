#include "hw/loop_stats.h"

#include <gtest/gtest.h>

namespace rg::hw {
namespace {

TEST(LoopStats, PeriodJitterAndOverruns) {
  LoopStats s(0.001);
  double t = 10.0;
  s.tick(t);
  // 98 on time, one 0.2 ms late (and the next early to keep the schedule), one 2 ms stall
  for (int k = 0; k < 97; ++k) s.tick(t += 0.001);
  s.tick(t += 0.0012);
  s.tick(t += 0.0008);
  s.tick(t += 0.002);
  EXPECT_EQ(s.cycles(), 100u);
  EXPECT_NEAR(s.max_period(), 0.002, 1e-12);
  EXPECT_NEAR(s.min_period(), 0.0008, 1e-12);
  EXPECT_NEAR(s.max_jitter(), 0.001, 1e-12);
  EXPECT_EQ(s.overruns(), 1u);
  EXPECT_NEAR(s.mean_period(), (0.097 + 0.004) / 100, 1e-12);
  EXPECT_LE(s.jitter_quantile(0.97), 2e-6);  // on-time cycles: below 1 us (+ bin)
  EXPECT_NEAR(s.jitter_quantile(1.0), 1.001e-3, 2e-6);
  EXPECT_NE(s.summary().find("100 cycles"), std::string::npos);
}

}  // namespace
}  // namespace rg::hw
