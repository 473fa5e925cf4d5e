#pragma once
// Scenario -> controller configuration. The three controllers of Sec. V-A are built from the
// same scenario and differ only in their reflex switches and their nominal hand pose.

#include "control/grasp_controller_config.h"
#include "scenario/scenario.h"

namespace rg {

GraspControllerConfig make_controller_config(const Scenario& scenario, ControllerKind kind);

}  // namespace rg
