#pragma once
// One reflex (or baseline) grasp trial of a scenario, narrated as it goes: the controller of
// controller.kind, the object at task.target_xy + object.offset. What `reflexgrasp run` and
// `reflexgrasp render` simulate.

#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>

#include "control/reflex_run_plan.h"
#include "trial/grasp_trial.h"

namespace rg {

// Which trial of the scenario to run: the controller, the object's offset from the nominal
// location [m] and the trial's seed (a grid study's cell: trial_seed(seed, kind, cell)).
struct GraspRunSpec {
  ControllerKind kind = ControllerKind::kFull;
  std::array<double, 2> offset{};
  std::uint64_t seed = 0;
};

// `log`: phase changes and sensor lines every 0.25 s (nullptr: quiet). `attach` sees the backend
// before the first step (a video recorder); `live` is kept current for overlays.
TrialResult run_grasp(const Scenario& scenario, const GraspRunSpec& spec, std::FILE* log,
                      const std::function<void(SimBackend&)>& attach = {},
                      GraspStatus* live = nullptr);
// The scenario's own trial: controller.kind, object.offset, and the scenario's seed as it is.
TrialResult run_grasp(const Scenario& scenario, std::FILE* log,
                      const std::function<void(SimBackend&)>& attach = {},
                      GraspStatus* live = nullptr);
// The outcome and what led to it: one line, then one of where the object went, and a line for
// command violations when there were any.
void print_grasp_outcome(std::FILE* out, const TrialResult& result);

// The scenario's run for any backend: controller.kind's configuration and the goal the
// simulated trial commands (GraspTrialRunner::goal(): task.target_xy at the object's centre
// height, from the scenario's object model on scene.surface_z; task.place_xy;
// task.approach_yaw). A real cell without a planner has no better source of the height.
ReflexRunPlan reflex_run_plan(const Scenario& scenario);

}  // namespace rg
