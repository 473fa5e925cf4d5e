#include "hw/loop_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rg::hw {

LoopStats::LoopStats(double nominal_period) : nominal_(nominal_period), histogram_(20001, 0) {}

void LoopStats::reset() {
  last_ = -1.0;
  periods_ = overruns_ = 0;
  sum_ = sum_sq_ = min_ = max_ = max_jitter_ = 0.0;
  std::fill(histogram_.begin(), histogram_.end(), 0);
}

void LoopStats::tick(double t) {
  if (last_ >= 0.0) {
    const double p = t - last_;
    if (periods_ == 0 || p < min_) min_ = p;
    if (periods_ == 0 || p > max_) max_ = p;
    ++periods_;
    sum_ += p;
    sum_sq_ += p * p;
    const double jitter = std::abs(p - nominal_);
    max_jitter_ = std::max(max_jitter_, jitter);
    const auto bin = static_cast<std::size_t>(jitter * 1e6);
    ++histogram_[std::min(bin, histogram_.size() - 1)];
    if (p > 1.5 * nominal_) ++overruns_;
  }
  last_ = t;
}

double LoopStats::mean_period() const { return periods_ ? sum_ / periods_ : 0.0; }

double LoopStats::std_period() const {
  if (periods_ < 2) return 0.0;
  const double m = mean_period();
  return std::sqrt(std::max(0.0, sum_sq_ / periods_ - m * m));
}

double LoopStats::jitter_quantile(double fraction) const {
  if (periods_ == 0) return 0.0;
  const double want = fraction * static_cast<double>(periods_);
  double seen = 0.0;
  for (std::size_t i = 0; i < histogram_.size(); ++i) {
    seen += histogram_[i];
    if (seen >= want) return (static_cast<double>(i) + 1.0) * 1e-6;
  }
  return max_jitter_;
}

std::string LoopStats::summary() const {
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "loop: %llu cycles at %.1f Hz nominal; period mean %.3f ms, std %.3f ms, "
                "min %.3f ms, max %.3f ms; jitter p99 %.3f ms, max %.3f ms; overruns %llu",
                static_cast<unsigned long long>(periods_), 1.0 / nominal_, mean_period() * 1e3,
                std_period() * 1e3, min_ * 1e3, max_ * 1e3, jitter_quantile(0.99) * 1e3,
                max_jitter_ * 1e3, static_cast<unsigned long long>(overruns_));
  return buf;
}

}  // namespace rg::hw
