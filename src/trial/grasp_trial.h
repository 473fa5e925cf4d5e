#pragma once
// One simulated pick-and-place trial: the object displaced from the nominal grasp location, the
// controller commanded to that nominal location, and the outcome judged from the simulation's
// ground truth (docs/design.md, "The trial": the controller never sees it).

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "control/grasp_controller.h"
#include "scenario/scenario.h"
#include "sim/sim_backend.h"
#include "trial/trial_record.h"

namespace rg {

struct TrialTick {
  const RobotState& state;
  const SensorFrame& sensors;
  const GraspStatus& status;
  const SimBackend& backend;
};
using TrialObserver = std::function<void(const TrialTick&)>;

// Everything a trial reports beyond its CSV row.
struct TrialResult {
  TrialRecord record;
  GraspStatus status;
  double simulated = 0.0;               // [s]
  std::string first_command_violation;  // CommandCheck::first(), empty when none
};

class GraspTrialRunner {
 public:
  // `model` (the scenario's scene with body "object") is shared, read-only, between runners.
  GraspTrialRunner(const mjModel* model, const Scenario& scenario);

  TrialResult run(ControllerKind kind, const std::array<double, 2>& offset, std::uint64_t seed,
                  const TrialObserver& observer = {},
                  const std::function<void(SimBackend&)>& on_backend = {}) const;

  // The goal every trial is commanded: the nominal location at the object's centre height.
  const Goal& goal() const { return goal_; }
  // The arm at the trial's start: at the pre-grasp (task.start_at_pregrasp) or at arm.home_palm.
  const std::array<double, kArmJoints>& start_q() const { return start_q_; }

 private:
  const mjModel* model_;
  Scenario scenario_;
  Goal goal_;
  std::array<double, kArmJoints> start_q_{};
};

// Seed of one trial, from the study seed, the controller and the cell (independent of --jobs
// and of which controllers run).
std::uint64_t trial_seed(std::uint64_t seed, ControllerKind kind, int cell);

}  // namespace rg
