#pragma once
// One finished trial of a study: a row of trials.csv. Offsets in millimetres (DESIGN.md §5),
// times in simulated seconds.

#include <string>

namespace rg {

enum class TrialOutcome {
  kSuccess,
  kMissed,       // never held the object (it stayed on the table, standing)
  kKnockedOver,  // the object fell over before it was lifted
  kDropped,      // lifted, then lost, or not left standing at the place position
  kTimeout,      // the controller did not finish within the trial's time limit
  kSimFault,     // MuJoCo raised a warning (the trial's physics is not trustworthy)
};

const char* to_string(TrialOutcome outcome);
// Throws ConfigError for an unknown name (a corrupt trials.csv).
TrialOutcome outcome_from_string(const std::string& name);

struct TrialRecord {
  std::string controller;  // baseline | partial | full
  int cell = 0;            // index in the study's cell order (row-major over the grid)
  int ix = 0, iy = 0;      // grid indices; offset = index * step
  double dx_mm = 0.0;      // object offset from the nominal grasp location, world x [mm]
  double dy_mm = 0.0;      // world y [mm]
  bool success = false;
  TrialOutcome outcome = TrialOutcome::kMissed;
  double time_to_grasp = -1.0;  // [s] from start to a declared grasp (-1: none)
  double trial_time = 0.0;      // [s] simulated until the trial ended
  int regrasps = 0;
  std::string regrasp_kinds;  // e.g. "pull+pinch" ('+'-separated, empty when none)
  double peak_force = 0.0;    // [N] largest fingertip contact force
  std::string trigger;        // what started the grasp (near, tips, occlude, target, none)
  std::string fault;          // the MuJoCo warning for sim faults
  // safety under faults (simulation ground truth): the largest force one finger or the palm
  // exerted on the object [N], and the controller ticks whose command broke a limit
  // (experiment/command_check.h)
  double peak_grip_force = 0.0;
  int command_violations = 0;
};

}  // namespace rg
