#pragma once
// `reflexgrasp run --backend=can`: the reflex controller's loop on the real robot (or the
// emulator), with the real-time set-up and the end-of-run report that only hardware has. What is
// commanded (controller and goal) comes from the caller, decided from the scenario
// (trial/grasp_run.h reflex_run_plan), as for the simulated run.

#include <cstdio>
#include <string>

#include "control/grasp_phase.h"
#include "control/reflex_run_plan.h"
#include "core/backend.h"
#include "core/loop_pacing.h"
#include "scenario/scenario.h"

namespace rg::hw {

struct CanRunOptions {
  std::string transport;        // udp:HOST:PORT | can:IFACE: the drives' bus
  std::string iface;            // SocketCAN interface (can0)
  std::string board_transport;  // the gripper board's own bus; empty: on the drives'
  std::string board_iface;
  std::string realtime = "ignore";  // enforce | ignore
  double watchdog_ms = 10.0;        // reply timeout; more for a UDP tunnel over a network
  // where the loop's last ticks (state, sensors, command) go when a fault ends the run
  std::string records = "can_fault_records.csv";
};

// ticks kept for the fault report: half a second at 1 kHz
inline constexpr int kFaultRecords = 500;

struct ReflexRunResult {
  GraspStatus status;
  RobotState state;  // the last read
  SensorFrame sensors;
  bool timed_out = false;           // task.time_limit before the controller finished
  Status stopped_by = Status::kOk;  // the backend's read/write status that ended the loop
  std::string records_path;         // written when a fault ended the loop; empty otherwise
  int records_kept = 0;             // ticks in it
};

// configure, activate, then the control loop (read -> GraspController::update -> write, paced by
// `pacing`) until the controller finishes or the plan's time limit, then deactivate. Phase
// transitions and the outcome line are printed to `log`. When a fault (Status::kError) ends the
// loop and `records_csv` is not empty, the last kFaultRecords ticks are written there.
ReflexRunResult run_reflex_loop(Backend& backend, const ReflexRunPlan& plan, LoopPacing& pacing,
                                std::FILE* log, const std::string& records_csv = {});

// Runs the reflex grasp over CAN; returns the process exit code (1 when a fault stopped the
// robot; a failed grasp is an outcome, not an error). Throws rg::ConfigError for a bad bus, an
// absent device or a refused real-time set-up.
int run_on_can(const Scenario& scenario, const ReflexRunPlan& plan, const CanRunOptions& options,
               std::FILE* log);

}  // namespace rg::hw
