#pragma once
// 95 % confidence intervals for the success-probability study: the Wilson score interval of a
// binomial proportion (right at p = 0 and 1 and for few trials, where the normal approximation
// gives [0, 0] or leaves [0, 1]), and Student's t interval of a mean.

#include <vector>

namespace rg {

struct Interval {
  double lo = 0.0, hi = 0.0;
};

// successes of trials at z = 1.96; {0, 1} for no trials.
Interval wilson_interval(int successes, int trials, double z = 1.959964);

// mean +- t(0.975, n - 1) * sd / sqrt(n); {mean, mean} for fewer than 2 values.
Interval mean_interval(const std::vector<double>& values);

double mean_of(const std::vector<double>& values);  // NaN when empty

}  // namespace rg
