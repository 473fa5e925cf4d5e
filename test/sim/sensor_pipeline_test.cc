#include "sim/sensor_pipeline.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

SensorFrame frame_with(double d) {
  SensorFrame f;
  f.proximity.fill(d);
  f.tip[0].force = {0, 0, d};
  return f;
}

TEST(SensorPipeline, SampleAndHoldWithoutLatency) {
  SensorPipeline p(SensorConfig{}, 1);
  p.push(0.000, frame_with(0.10));
  p.push(0.005, frame_with(0.08));
  EXPECT_DOUBLE_EQ(p.visible(0.004).proximity[0], 0.10);  // held
  EXPECT_DOUBLE_EQ(p.visible(0.005).proximity[0], 0.08);
}

TEST(SensorPipeline, LatencyDelaysEachChannelGroup) {
  SensorConfig c;
  c.tof_latency = 0.010;
  c.force_latency = 0.0;
  SensorPipeline p(c, 1);
  p.push(0.000, frame_with(0.10));
  p.push(0.005, frame_with(0.08));
  p.push(0.010, frame_with(0.06));
  const SensorFrame& f = p.visible(0.012);
  EXPECT_DOUBLE_EQ(f.proximity[0], 0.10);     // sample of t = 0 is the newest 10 ms old
  EXPECT_DOUBLE_EQ(f.tip[0].force[2], 0.06);  // force has no latency
  EXPECT_DOUBLE_EQ(f.timestamp, 0.0);
}

TEST(SensorPipeline, NothingSeenBeforeTheFirstLatentSampleReadsMaxRange) {
  SensorConfig c;
  c.tof_latency = 0.05;
  SensorPipeline p(c, 1);
  p.push(0.0, frame_with(0.01));
  EXPECT_DOUBLE_EQ(p.visible(0.01).proximity[3], c.tof_max_range);
}

TEST(SensorPipeline, NoiseIsSeededAndBounded) {
  SensorConfig c;
  c.tof_noise_std = 0.005;
  SensorPipeline a(c, 42), b(c, 42), other(c, 43);
  double sum_sq = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    a.push(i * 0.005, frame_with(0.1));
    b.push(i * 0.005, frame_with(0.1));
    other.push(i * 0.005, frame_with(0.1));
    const double da = a.visible(i * 0.005).proximity[0];
    EXPECT_EQ(da, b.visible(i * 0.005).proximity[0]);
    EXPECT_GE(da, 0.0);
    EXPECT_LE(da, c.tof_max_range);
    sum_sq += (da - 0.1) * (da - 0.1);
    if (i == n - 1) {
      EXPECT_NE(da, other.visible(i * 0.005).proximity[0]);
    }
  }
  // sample std within 10% of the configured one (n = 2000: standard error ~1.6%)
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.005, 0.0005);
}

}  // namespace
}  // namespace rg
