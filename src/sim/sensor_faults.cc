#include "sim/sensor_faults.h"

#include <algorithm>

namespace rg {
namespace {

// the faults draw from their own stream: a fixed odd constant keeps it apart from the noise's
constexpr std::uint64_t kFaultStream = 0xD1B54A32D192ED03ull;

}  // namespace

SensorFaults::SensorFaults(const SensorFaultConfig& faults, const SensorConfig& sensors,
                           std::uint64_t seed)
    : faults_(faults),
      max_range_(sensors.tof_max_range),
      contact_floor_(sensors.contact_force_floor) {
  if (faults.dead_tip == "left") dead_tip_ = 0;
  if (faults.dead_tip == "right") dead_tip_ = 1;
  tof_faults_ =
      faults.tof_dropout > 0 || faults.tof_spike_prob > 0 || faults.tof_stuck_channel >= 0;
  force_faults_ = faults.force_bias != 0 || faults.force_noise_std > 0;
  any_ = tof_faults_ || force_faults_ || dead_tip_ >= 0;
  reset(seed);
}

void SensorFaults::reset(std::uint64_t seed) {
  rng_.seed(seed ^ kFaultStream);
  uniform_.reset();
  normal_.reset();
  stuck_latched_ = false;
  stuck_value_ = max_range_;
}

void SensorFaults::apply(double time, SensorFrame& s) {
  if (!any_) return;
  if (tof_faults_) {
    for (int c = 0; c < kNumProximity; ++c) {
      double& d = s.proximity[c];
      if (faults_.tof_spike_prob > 0 && uniform_(rng_) < faults_.tof_spike_prob) {
        const double sign = uniform_(rng_) < 0.5 ? -1.0 : 1.0;
        d = std::clamp(d + sign * faults_.tof_spike_size, 0.0, max_range_);
      }
      // a lost reading overrides a spike: the firmware reports max range for it
      if (faults_.tof_dropout > 0 && uniform_(rng_) < faults_.tof_dropout) d = max_range_;
    }
    const int stuck = faults_.tof_stuck_channel;
    if (stuck >= 0 && time >= faults_.tof_stuck_time - 1e-12) {
      // the first sample at or after the freeze time is the value it keeps
      if (!stuck_latched_) {
        stuck_latched_ = true;
        stuck_value_ = s.proximity[stuck];
      }
      s.proximity[stuck] = stuck_value_;
    }
  }
  if (force_faults_) {
    for (auto& tip : s.tip) {
      if (faults_.force_noise_std > 0) {
        for (double& f : tip.force) f += faults_.force_noise_std * normal_(rng_);
      }
      tip.force[2] += faults_.force_bias;
      // the sensor's own contact flag thresholds the normal force it measures
      tip.in_contact = tip.force[2] > contact_floor_;
    }
  }
  if (dead_tip_ >= 0) s.tip[dead_tip_] = FingertipContact{};
}

}  // namespace rg
