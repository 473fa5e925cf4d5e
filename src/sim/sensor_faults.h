#pragma once
// Injected sensor faults (scenario section `faults.*`), applied to each new sample in the
// SensorPipeline after its noise: ToF dropouts (a reading lost reads max range, as the
// VL6180X-class firmware reports it), a stuck ToF channel, ToF spikes, fingertip force bias and
// extra noise, and a dead fingertip sensor. Extra ToF latency is the pipeline's (it only moves
// the visible sample). Seeded from the trial seed through their own generator, so turning a fault
// on does not change the pipeline's own noise draws; with every fault off nothing is drawn and
// samples pass unchanged. No allocation.

#include <array>
#include <cstdint>
#include <random>

#include "core/sensor_frame.h"
#include "scenario/scenario.h"

namespace rg {

class SensorFaults {
 public:
  SensorFaults(const SensorFaultConfig& faults, const SensorConfig& sensors, std::uint64_t seed);

  void reset(std::uint64_t seed);
  // Corrupts one sample taken at `time` [s] in place.
  void apply(double time, SensorFrame& sample);
  bool any() const { return any_; }

 private:
  SensorFaultConfig faults_;
  double max_range_, contact_floor_;
  int dead_tip_ = -1;  // kLeft / kRight, -1 none
  bool any_ = false, tof_faults_ = false, force_faults_ = false;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool stuck_latched_ = false;
  double stuck_value_ = 0.0;
};

}  // namespace rg
