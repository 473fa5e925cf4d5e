#pragma once
// Period and jitter of the hardware loop, measured at the start of every cycle. No allocation
// after construction (the jitter histogram is sized up front).

#include <cstdint>
#include <string>
#include <vector>

namespace rg::hw {

class LoopStats {
 public:
  explicit LoopStats(double nominal_period = 1e-3);

  void reset();
  // A cycle started at `t` [s, monotonic].
  void tick(double t);

  std::uint64_t cycles() const { return periods_; }
  double mean_period() const;
  double std_period() const;
  double min_period() const { return min_; }
  double max_period() const { return max_; }
  // |period - nominal| below which `fraction` of the cycles fall [s] (histogram, 1 us bins).
  double jitter_quantile(double fraction) const;
  double max_jitter() const { return max_jitter_; }
  // cycles that took longer than 1.5 nominal periods
  std::uint64_t overruns() const { return overruns_; }

  // One line: "loop: N cycles at X Hz, period mean/std/min/max ..., jitter p99/max ..., overruns".
  std::string summary() const;

 private:
  double nominal_;
  double last_ = -1.0;
  std::uint64_t periods_ = 0, overruns_ = 0;
  double sum_ = 0.0, sum_sq_ = 0.0, min_ = 0.0, max_ = 0.0, max_jitter_ = 0.0;
  std::vector<std::uint32_t> histogram_;  // jitter in 1 us bins; the last bin collects the rest
};

}  // namespace rg::hw
