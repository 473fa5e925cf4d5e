#pragma once
// What one reflex run on any backend commands: the controller and the goal, decided once from
// the scenario by the caller (src/trial/grasp_run.h), so that the simulation and the robot
// run the very same thing and the hardware side needs neither the experiment layer nor a model.

#include <string>

#include "control/grasp_controller_config.h"
#include "core/goal.h"

namespace rg {

struct ReflexRunPlan {
  std::string controller;  // baseline | partial | full (for the log)
  GraspControllerConfig config;
  Goal goal;
  double time_limit = 0.0;  // [s] task.time_limit
};

}  // namespace rg
