#pragma once
// One reflex (or baseline) grasp trial of a scenario, narrated as it goes: the controller of
// controller.kind, the object at task.target_xy + object.offset. What `reflexgrasp run` and
// `reflexgrasp render` simulate.

#include <cstdio>
#include <functional>

#include "experiment/grasp_trial.h"

namespace rg {

// `log`: phase changes and sensor lines every 0.25 s (nullptr: quiet). `attach` sees the backend
// before the first step (a video recorder); `live` is kept current for overlays.
TrialResult run_grasp(const Scenario& scenario, std::FILE* log,
                      const std::function<void(SimBackend&)>& attach = {},
                      GraspStatus* live = nullptr);
// One line: the outcome and what led to it.
void print_grasp_outcome(std::FILE* out, const TrialResult& result);

}  // namespace rg
