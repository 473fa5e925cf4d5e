#pragma once
// What stands between the ideal measurement and the controller: sampling at the sensor rate,
// seeded Gaussian noise, latency (a sample becomes visible `latency` after it was taken) and
// sample-and-hold between samples. Fixed capacity: no allocation after construction.

#include <array>
#include <random>

#include "core/sensor_frame.h"
#include "scenario/scenario.h"
#include "sim/sensor_faults.h"

namespace rg {

class SensorPipeline {
 public:
  SensorPipeline(const SensorConfig& config, std::uint64_t seed,
                 const SensorFaultConfig& faults = {});

  // A new ideal sample taken at `time`; noise is added here, in sampling order.
  void push(double time, const SensorFrame& ideal);
  // The frame the controller sees at `now`: the newest samples old enough for each latency.
  const SensorFrame& visible(double now);
  void reset(std::uint64_t seed);

 private:
  static constexpr int kCapacity = 512;  // 2.5 s at 200 Hz: bounds the usable latency
  SensorConfig config_;
  SensorFaults faults_;
  double tof_latency_;  // [s] the sensor's plus an injected extra latency
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<SensorFrame, kCapacity> ring_{};
  int count_ = 0;  // samples pushed in total
  SensorFrame out_{};
};

}  // namespace rg
