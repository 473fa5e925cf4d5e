#pragma once
// One reflex (or baseline) grasp trial of a scenario, narrated as it goes: the controller of
// controller.kind, the object at task.target_xy + object.offset. What `reflexgrasp run` and
// `reflexgrasp render` simulate.

#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>

#include "experiment/grasp_trial.h"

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

}  // namespace rg
