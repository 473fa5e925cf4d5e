#pragma once
// One simulated run of a scenario, reported as it goes: the arm moves from its home pose to the
// scenario's pre-grasp pose beside the object, opens and then closes the hand, and the sensor
// readings are printed along the way.

#include <cstdio>
#include <string>

#include "scenario/scenario.h"

namespace rg {

struct SingleRunReport {
  double palm_error = 0.0;  // [m] |palm - commanded pre-grasp| at the end
  double peak_tip_force = 0.0;
  bool left_contact = false, right_contact = false;
  std::string fault;  // empty when the simulation stayed healthy
};

SingleRunReport run_single_demo(const Scenario& scenario, std::FILE* log);

}  // namespace rg
