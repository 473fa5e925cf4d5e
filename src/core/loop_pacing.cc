#include "core/loop_pacing.h"

#include <chrono>
#include <thread>
#include <utility>

#include "core/error.h"

namespace rg {

LoopClock steady_loop_clock() {
  using Clock = std::chrono::steady_clock;
  return {[] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); },
          [](double t) {
            std::this_thread::sleep_until(Clock::time_point(
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t))));
          }};
}

DeadlinePacing::DeadlinePacing(double period, LoopClock clock)
    : period_(period), clock_(std::move(clock)) {
  RG_CHECK(period > 0.0, "DeadlinePacing needs a positive period");
}

void DeadlinePacing::wait() {
  if (ticks_++ == 0) {
    next_deadline_ = clock_.now() + period_;
    return;
  }
  if (clock_.now() > next_deadline_) ++overruns_;
  clock_.sleep_until(next_deadline_);
  const double t = clock_.now();
  next_deadline_ += period_;
  // after a stall, a fresh schedule instead of a burst of catch-up ticks
  if (next_deadline_ < t) next_deadline_ = t + period_;
}

}  // namespace rg
