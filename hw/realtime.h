#pragma once
// Real-time set-up of the hardware loop's process: mlockall so that no page fault
// stalls a cycle, and SCHED_FIFO so that the loop preempts ordinary work.
//   enforce: both must succeed, else rg::ConfigError with the fix;
//   ignore:  tried, and a failure is only reported.

#include <string>

namespace rg::hw {

enum class RealtimeMode { kIgnore, kEnforce };

// "enforce" | "ignore"; throws rg::ConfigError otherwise.
RealtimeMode parse_realtime_mode(const std::string& text);

struct RealtimeResult {
  bool memory_locked = false;
  bool fifo = false;
  std::string summary;  // one line for the log
};

RealtimeResult apply_realtime(RealtimeMode mode, int priority = 80);

}  // namespace rg::hw
