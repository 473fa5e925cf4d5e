#include "hw/realtime.h"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace rg::hw {

RealtimeMode parse_realtime_mode(const std::string& text) {
  if (text == "enforce") return RealtimeMode::kEnforce;
  if (text == "ignore") return RealtimeMode::kIgnore;
  throw ConfigError("--realtime: unknown value '" + text + "' (expected enforce|ignore)");
}

RealtimeResult apply_realtime(RealtimeMode mode, int priority) {
  RealtimeResult r;
  std::string lock_error, fifo_error;
  r.memory_locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  if (!r.memory_locked) lock_error = std::strerror(errno);
  sched_param p{};
  p.sched_priority = priority;
  r.fifo = sched_setscheduler(0, SCHED_FIFO, &p) == 0;
  if (!r.fifo) fifo_error = std::strerror(errno);
  const std::string fix =
      "run as root, or grant the user `rtprio 99` and `memlock unlimited` in "
      "/etc/security/limits.conf (or CAP_SYS_NICE + CAP_IPC_LOCK)";
  if (mode == RealtimeMode::kEnforce && !r.memory_locked) {
    throw ConfigError("--realtime=enforce: mlockall failed (" + lock_error + "); " + fix +
                      ", or use --realtime=ignore");
  }
  if (mode == RealtimeMode::kEnforce && !r.fifo) {
    throw ConfigError("--realtime=enforce: SCHED_FIFO priority " + std::to_string(priority) +
                      " refused (" + fifo_error + "); " + fix + ", or use --realtime=ignore");
  }
  r.summary = std::string("realtime: memory ") +
              (r.memory_locked ? "locked" : "not locked (" + lock_error + ")") + ", " +
              (r.fifo ? "SCHED_FIFO priority " + std::to_string(priority)
                      : "normal scheduling (SCHED_FIFO: " + fifo_error + ")");
  return r;
}

}  // namespace rg::hw
