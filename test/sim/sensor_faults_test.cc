// Each injected sensor fault does what its key says, seeded and with statistics inside binomial /
// chi-square tolerances of at least 5 sigma; with every fault off the pipeline is unchanged.

#include "sim/sensor_faults.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "scenario/scenario_loader.h"
#include "sim/sensor_pipeline.h"

namespace rg {
namespace {

constexpr double kDt = 0.005;  // 200 Hz
constexpr int kSamples = 4000;

SensorFrame ideal(double d, double fz) {
  SensorFrame f;
  f.proximity.fill(d);
  f.proximity_valid.fill(true);
  for (auto& tip : f.tip) {
    tip.force = {0.0, 0.0, fz};
    tip.theta = 0.3;
    tip.in_contact = fz > 0.05;
  }
  f.tip_valid = {true, true};
  return f;
}

TEST(SensorFaults, OffByDefaultLeavesThePipelineBitIdentical) {
  SensorConfig c;
  c.tof_noise_std = 0.004;
  c.force_noise_std = 0.1;
  EXPECT_FALSE(SensorFaults(SensorFaultConfig{}, c, 7).any());
  SensorPipeline plain(c, 7), with_default_faults(c, 7, SensorFaultConfig{});
  for (int i = 0; i < kSamples; ++i) {
    const double t = i * kDt;
    plain.push(t, ideal(0.1 + 0.01 * std::sin(i), 0.5));
    with_default_faults.push(t, ideal(0.1 + 0.01 * std::sin(i), 0.5));
    const SensorFrame& a = plain.visible(t);
    const SensorFrame& b = with_default_faults.visible(t);
    for (int k = 0; k < kNumProximity; ++k) ASSERT_EQ(a.proximity[k], b.proximity[k]);
    for (int f = 0; f < 2; ++f) {
      for (int k = 0; k < 3; ++k) ASSERT_EQ(a.tip[f].force[k], b.tip[f].force[k]);
      ASSERT_EQ(a.tip[f].in_contact, b.tip[f].in_contact);
    }
  }
}

TEST(SensorFaults, AFaultDoesNotShiftThePipelinesOwnNoise) {
  SensorConfig c;
  c.tof_noise_std = 0.004;
  SensorFaultConfig bias;
  bias.force_bias = 0.3;
  SensorPipeline plain(c, 3), biased(c, 3, bias);
  for (int i = 0; i < 500; ++i) {
    plain.push(i * kDt, ideal(0.1, 0.0));
    biased.push(i * kDt, ideal(0.1, 0.0));
    ASSERT_EQ(plain.visible(i * kDt).proximity[2], biased.visible(i * kDt).proximity[2]);
  }
}

TEST(SensorFaults, DropoutReadsMaxRangeAtItsRate) {
  SensorConfig c;
  SensorFaultConfig f;
  f.tof_dropout = 0.3;
  SensorFaults faults(f, c, 11);
  int dropped = 0, total = 0;
  for (int i = 0; i < kSamples; ++i) {
    SensorFrame s = ideal(0.08, 0.0);
    faults.apply(i * kDt, s);
    for (double d : s.proximity) {
      ++total;
      if (d == c.tof_max_range) {
        ++dropped;
      } else {
        ASSERT_EQ(d, 0.08);  // a reading that is not lost is untouched
      }
    }
  }
  // binomial: sigma = sqrt(0.3 * 0.7 / 28000) = 0.0027
  EXPECT_NEAR(static_cast<double>(dropped) / total, 0.3, 0.015);
}

TEST(SensorFaults, StuckChannelRepeatsItsReadingFromTheFreezeTime) {
  SensorConfig c;
  SensorFaultConfig f;
  f.tof_stuck_channel = kInR;
  f.tof_stuck_time = 0.1;
  SensorFaults faults(f, c, 1);
  for (int i = 0; i < 100; ++i) {
    const double t = i * kDt, d = 0.15 - 0.001 * i;
    SensorFrame s = ideal(d, 0.0);
    faults.apply(t, s);
    // the sample at t = 0.1 s (i = 20, d = 0.13) is the one it keeps
    EXPECT_DOUBLE_EQ(s.proximity[kInR], i < 20 ? d : 0.13) << "t=" << t;
    EXPECT_DOUBLE_EQ(s.proximity[kInL], d);
  }
}

TEST(SensorFaults, SpikesHaveTheirRateSizeAndBothSigns) {
  SensorConfig c;
  SensorFaultConfig f;
  f.tof_spike_prob = 0.1;
  f.tof_spike_size = 0.05;
  SensorFaults faults(f, c, 5);
  int up = 0, down = 0, total = 0;
  for (int i = 0; i < kSamples; ++i) {
    SensorFrame s = ideal(0.1, 0.0);
    faults.apply(i * kDt, s);
    for (double d : s.proximity) {
      ++total;
      if (std::abs(d - 0.15) < 1e-12) {
        ++up;
      } else if (std::abs(d - 0.05) < 1e-12) {
        ++down;
      } else {
        ASSERT_EQ(d, 0.1);
      }
    }
  }
  const int spikes = up + down;
  // binomial: sigma = sqrt(0.1 * 0.9 / 28000) = 0.0018; sign: sigma = sqrt(0.25 / 2800) = 0.0095
  EXPECT_NEAR(static_cast<double>(spikes) / total, 0.1, 0.01);
  EXPECT_NEAR(static_cast<double>(up) / spikes, 0.5, 0.05);
}

TEST(SensorFaults, SpikesStayInsideTheSensorRange) {
  SensorConfig c;
  SensorFaultConfig f;
  f.tof_spike_prob = 1.0;
  f.tof_spike_size = 0.5;
  SensorFaults faults(f, c, 5);
  for (int i = 0; i < 200; ++i) {
    SensorFrame s = ideal(0.1, 0.0);
    faults.apply(i * kDt, s);
    for (double d : s.proximity) EXPECT_TRUE(d == 0.0 || d == c.tof_max_range) << d;
  }
}

TEST(SensorFaults, ExtraLatencyDelaysOnlyTheTof) {
  SensorConfig c;
  c.tof_latency = 0.010;
  SensorFaultConfig f;
  f.tof_extra_latency = 0.020;
  SensorPipeline p(c, 1, f);
  for (int i = 0; i <= 20; ++i) p.push(i * kDt, ideal(0.001 * i, 0.01 * i));
  const SensorFrame& s = p.visible(20 * kDt);
  EXPECT_DOUBLE_EQ(s.proximity[0], 0.001 * 14);  // 30 ms old: sample 14 of 20
  EXPECT_DOUBLE_EQ(s.tip[0].force[2], 0.01 * 20);
}

TEST(SensorFaults, ForceBiasShiftsTheNormalForceAndFakesAContact) {
  SensorConfig c;
  SensorFaultConfig f;
  f.force_bias = 0.4;
  SensorFaults faults(f, c, 1);
  SensorFrame free = ideal(0.2, 0.0);
  faults.apply(0.0, free);
  for (const auto& tip : free.tip) {
    EXPECT_DOUBLE_EQ(tip.force[2], 0.4);
    EXPECT_DOUBLE_EQ(tip.force[0], 0.0);
    EXPECT_TRUE(tip.in_contact);  // a biased sensor reports contact in free air
  }
  f.force_bias = -2.0;
  SensorFaults negative(f, c, 1);
  SensorFrame pressing = ideal(0.2, 1.5);
  negative.apply(0.0, pressing);
  EXPECT_DOUBLE_EQ(pressing.tip[1].force[2], -0.5);
  EXPECT_FALSE(pressing.tip[1].in_contact);  // and misses a real one
}

TEST(SensorFaults, ExtraForceNoiseHasItsStandardDeviation) {
  SensorConfig c;
  SensorFaultConfig f;
  f.force_noise_std = 0.2;
  SensorFaults faults(f, c, 9);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (int i = 0; i < kSamples; ++i) {
    SensorFrame s = ideal(0.2, 1.0);
    faults.apply(i * kDt, s);
    for (const auto& tip : s.tip) {
      for (int k = 0; k < 3; ++k) {
        const double e = tip.force[k] - (k == 2 ? 1.0 : 0.0);
        sum += e;
        sum_sq += e * e;
        ++n;
      }
    }
  }
  // 24000 draws: the mean's sigma is 0.0013 N, the std's about 0.2 / sqrt(2 n) = 0.0009 N
  EXPECT_NEAR(sum / n, 0.0, 0.007);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.2, 0.005);
}

TEST(SensorFaults, DeadTipReadsNothingAndTheOtherIsUntouched) {
  SensorConfig c;
  SensorFaultConfig f;
  f.dead_tip = "left";
  SensorFaults faults(f, c, 1);
  SensorFrame s = ideal(0.05, 2.0);
  faults.apply(0.0, s);
  EXPECT_EQ(s.tip[0].force, (std::array<double, 3>{0, 0, 0}));
  EXPECT_FALSE(s.tip[0].in_contact);
  EXPECT_DOUBLE_EQ(s.tip[1].force[2], 2.0);
  EXPECT_TRUE(s.tip[1].in_contact);
  EXPECT_DOUBLE_EQ(s.proximity[kInL], 0.05);
}

TEST(SensorFaults, SeededAndRepeatableAfterReset) {
  SensorConfig c;
  SensorFaultConfig f;
  f.tof_dropout = 0.2;
  f.tof_spike_prob = 0.2;
  f.force_noise_std = 0.1;
  SensorFaults a(f, c, 21), b(f, c, 21), other(f, c, 22);
  int differ = 0;
  std::array<SensorFrame, 300> first;
  for (int i = 0; i < 300; ++i) {
    SensorFrame sa = ideal(0.1, 1.0), sb = sa, so = sa;
    a.apply(i * kDt, sa);
    b.apply(i * kDt, sb);
    other.apply(i * kDt, so);
    ASSERT_EQ(sa.proximity, sb.proximity);
    ASSERT_EQ(sa.tip[0].force, sb.tip[0].force);
    differ += sa.proximity != so.proximity;
    first[i] = sa;
  }
  EXPECT_GT(differ, 250);  // P(7 channels alike) = 0.64^7 (about 4 %) per sample
  a.reset(21);
  for (int i = 0; i < 300; ++i) {
    SensorFrame s = ideal(0.1, 1.0);
    a.apply(i * kDt, s);
    ASSERT_EQ(s.proximity, first[i].proximity);
  }
}

TEST(SensorFaults, ScenarioKeysAreCheckedWithTheirRanges) {
  const std::string file = std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml";
  const Scenario s = load_scenario(
      file, {"faults.tof_dropout=0.2", "faults.dead_tip=right", "faults.tof_stuck_channel=3"});
  EXPECT_DOUBLE_EQ(s.faults.tof_dropout, 0.2);
  EXPECT_EQ(s.faults.dead_tip, "right");
  EXPECT_EQ(s.faults.tof_stuck_channel, 3);
  EXPECT_THROW(load_scenario(file, {"faults.dead_tip=middle"}), ConfigError);
  EXPECT_THROW(load_scenario(file, {"faults.tof_stuck_channel=7"}), ConfigError);
  EXPECT_THROW(load_scenario(file, {"faults.tof_dropout=1.5"}), ConfigError);
}

}  // namespace
}  // namespace rg
