#pragma once
// Which physics steps a fixed-rate loop ticks on. Tick i is due at time i / hz; it runs on the
// first physics step that starts at or after that time. Integer step counting keeps the schedule
// exact over long runs (no accumulated floating-point drift).

#include <cmath>
#include <cstdint>

namespace rg {

class RateSchedule {
 public:
  RateSchedule() = default;
  RateSchedule(double hz, double dt) : period_steps_(1.0 / (hz * dt)) {}

  // True when a tick is due at `step`; advances past every tick that falls before the next step.
  bool due(std::int64_t step) {
    bool fired = false;
    while (next_step() <= step) {
      ++tick_;
      fired = true;
    }
    return fired;
  }
  std::int64_t next_step() const {
    return static_cast<std::int64_t>(std::ceil(tick_ * period_steps_ - 1e-9));
  }
  void reset() { tick_ = 0; }

 private:
  double period_steps_ = 1.0;
  std::int64_t tick_ = 0;
};

}  // namespace rg
