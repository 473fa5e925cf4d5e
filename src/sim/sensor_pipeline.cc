#include "sim/sensor_pipeline.h"

#include <algorithm>

namespace rg {

SensorPipeline::SensorPipeline(const SensorConfig& config, std::uint64_t seed,
                               const SensorFaultConfig& faults)
    : config_(config),
      faults_(faults, config, seed),
      tof_latency_(config.tof_latency + faults.tof_extra_latency),
      rng_(seed) {
  reset(seed);
}

void SensorPipeline::reset(std::uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  faults_.reset(seed);
  count_ = 0;
  out_ = SensorFrame{};
  out_.proximity.fill(config_.tof_max_range);  // nothing seen before the first sample
}

void SensorPipeline::push(double time, const SensorFrame& ideal) {
  SensorFrame s = ideal;
  s.timestamp = time;
  if (config_.tof_noise_std > 0) {
    for (double& d : s.proximity) {
      d = std::clamp(d + config_.tof_noise_std * normal_(rng_), 0.0, config_.tof_max_range);
    }
  }
  if (config_.force_noise_std > 0) {
    for (auto& tip : s.tip) {
      for (double& f : tip.force) f += config_.force_noise_std * normal_(rng_);
    }
  }
  faults_.apply(time, s);
  ring_[count_ % kCapacity] = s;
  ++count_;
}

const SensorFrame& SensorPipeline::visible(double now) {
  // newest sample at most `latency` old; both parts searched backwards from the newest
  auto newest = [&](double latency) -> const SensorFrame* {
    const int oldest = std::max(0, count_ - kCapacity);
    for (int i = count_ - 1; i >= oldest; --i) {
      const SensorFrame& s = ring_[i % kCapacity];
      if (s.timestamp <= now - latency + 1e-12) return &s;
    }
    return nullptr;
  };
  if (const SensorFrame* tof = newest(tof_latency_)) {
    out_.proximity = tof->proximity;
    out_.proximity_valid = tof->proximity_valid;
    out_.timestamp = tof->timestamp;
  }
  if (const SensorFrame* tip = newest(config_.force_latency)) {
    out_.tip = tip->tip;
    out_.tip_valid = tip->tip_valid;
    out_.timestamp = std::min(out_.timestamp, tip->timestamp);
  }
  return out_;
}

}  // namespace rg
