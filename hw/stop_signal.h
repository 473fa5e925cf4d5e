#pragma once
// Ctrl-C (SIGINT) and SIGTERM set a process-wide flag that the hardware loop polls every cycle;
// the handler does nothing else, so it is async-signal-safe, and the loop then stops the robot
// the orderly way (damping, then exit motor mode).

namespace rg::hw {

class StopSignal {
 public:
  // Installs the handlers (idempotent; counts nested installs) and clears the flag.
  static void install();
  // Restores the previous handlers when the last installer leaves.
  static void uninstall();
  static bool requested();
  static void request();  // what the handler does; also for tests
  static void clear();
};

}  // namespace rg::hw
