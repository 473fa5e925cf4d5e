#pragma once
// `reflexgrasp run --backend=can`: the reflex controller's loop on the real robot (or the
// emulator), with the real-time set-up and the end-of-run report that only hardware has.

#include <cstdio>
#include <string>

#include "control/grasp_phase.h"
#include "core/backend.h"
#include "core/goal.h"
#include "scenario/scenario.h"

namespace rg::hw {

struct CanRunOptions {
  std::string transport;        // udp:HOST:PORT | can:IFACE: the drives' bus
  std::string iface;            // SocketCAN interface (can0)
  std::string board_transport;  // the gripper board's own bus; empty: on the drives'
  std::string board_iface;
  std::string realtime = "ignore";  // enforce | ignore
  double watchdog_ms = 10.0;        // reply timeout; more for a UDP tunnel over a network
};

// The goal the simulated trial commands (GraspTrialRunner::goal()): task.target_xy at the
// object's centre height, task.place_xy, task.approach_yaw. The height comes from the scenario's
// object (models/objects/<kind>.xml at object.scale on scene.surface_z), the description the
// emulator simulates; a real cell without a planner has no better source.
Goal reflex_goal(const Scenario& scenario);

struct ReflexRunResult {
  GraspStatus status;
  RobotState state;  // the last read
  SensorFrame sensors;
  bool timed_out = false;           // task.time_limit before the controller finished
  Status stopped_by = Status::kOk;  // the backend's read/write status that ended the loop
};

// configure, activate, then read -> GraspController::update -> write at the backend's rate until
// the controller finishes or task.time_limit, then deactivate. The controller is the scenario's
// controller.kind; phase transitions and the outcome line are printed to `log`.
ReflexRunResult run_reflex_loop(Backend& backend, const Scenario& scenario, std::FILE* log);

// Runs the reflex grasp over CAN; returns the process exit code (1 when a fault stopped the
// robot; a failed grasp is an outcome, not an error). Throws rg::ConfigError for a bad bus, an
// absent device or a refused real-time set-up.
int run_on_can(const Scenario& scenario, const CanRunOptions& options, std::FILE* log);

}  // namespace rg::hw
