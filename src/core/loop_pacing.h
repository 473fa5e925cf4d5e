#pragma once
// When the control loop's next tick may start. Simulated time needs no pacing (the backend's
// step is the clock); hardware runs on absolute deadlines, so one slow cycle does not shift every
// later one, and a missed deadline is counted as an overrun and starts a fresh schedule instead of
// a burst of catch-up cycles.

#include <cstdint>
#include <functional>

namespace rg {

class LoopPacing {
 public:
  virtual ~LoopPacing() = default;
  // Called before every read; returns once the tick may start.
  virtual void wait() = 0;
};

// Simulated time: every tick starts at once.
class NoPacing final : public LoopPacing {
 public:
  void wait() override {}
};

// Monotonic seconds and a sleep until such a time: the steady clock unless a test drives it.
struct LoopClock {
  std::function<double()> now;
  std::function<void(double)> sleep_until;
};
LoopClock steady_loop_clock();

class DeadlinePacing final : public LoopPacing {
 public:
  explicit DeadlinePacing(double period, LoopClock clock = steady_loop_clock());

  // The first call returns at once and starts the schedule.
  void wait() override;

  double period() const { return period_; }
  // ticks whose deadline had already passed when the loop asked for it
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  double period_;
  LoopClock clock_;
  double next_deadline_ = 0.0;
  std::uint64_t ticks_ = 0, overruns_ = 0;
};

}  // namespace rg
