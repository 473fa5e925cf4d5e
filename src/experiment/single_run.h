#pragma once
// One simulated run of a scenario, reported as it goes: the arm moves from its home pose to the
// scenario's pre-grasp pose beside the object, opens and then closes the hand, and the sensor
// readings are printed along the way.

#include <cstdio>
#include <functional>
#include <string>

#include "core/backend.h"
#include "scenario/scenario.h"

namespace rg {

class SimBackend;

struct SingleRunReport {
  double palm_error = 0.0;  // [m] |palm - commanded pre-grasp| at the end
  double peak_tip_force = 0.0;
  bool left_contact = false, right_contact = false;
  std::string fault;  // empty when the simulation stayed healthy
};

// `attach`, if set, sees the backend before the first step (e.g. to record a video).
SingleRunReport run_single_demo(const Scenario& scenario, std::FILE* log,
                                const std::function<void(SimBackend&)>& attach = {});

// The backend-agnostic part of the demo (sim or hardware): configure and activate `backend`, run
// the scripted controller until run.duration of the backend's time, printing the sensors every
// 0.25 s, then deactivate. Returns the last state and sensors read.
struct DemoLoopResult {
  RobotState state;
  SensorFrame sensors;
};
DemoLoopResult run_demo_loop(Backend& backend, const Scenario& scenario, std::FILE* log);

}  // namespace rg
