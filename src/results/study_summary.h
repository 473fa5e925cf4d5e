#pragma once
// The grid study's numbers (paper Sec. V-A, Fig. 6), computed only from trials.csv rows plus the
// study's geometry, so every reported number can be reproduced from trials.csv. Written as
// DIR/summary.json (docs/design.md, "Results") and printed as a terminal table beside the paper's
// numbers.

#include <array>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

// write_file_atomically: the study writers that include this header write their files with it
#include "core/atomic_file.h"
#include "sim/model_files.h"
#include "trial/trial_record.h"

namespace rg {

inline constexpr int kNumOutcomes = 7;  // TrialOutcome's values

// What the rows do not say about the study.
struct StudyInfo {
  std::string scenario;  // scenario name or file, as the user gave it
  std::uint64_t seed = 0;
  double step_mm = 12.5;  // grid spacing; one cell covers step_mm^2
  // inclusive grid extents in cell indices; offset = index * step_mm (world x / y)
  int ix_min = 0, ix_max = 0;
  int iy_min = 0, iy_max = 0;
  double nominal_x_m = 0.0, nominal_y_m = 0.0;  // world nominal grasp location [m]
  // the study's controllers in order; controllers found only in the rows follow in the order
  // baseline, partial, full, then by name
  std::vector<std::string> controllers;
  // every file the model read (sim/model_files.h), so the results say which model ran
  std::vector<ModelFileEntry> model_files;
};

using GridCell = std::pair<int, int>;  // (ix, iy)

struct ControllerSummary {
  std::string name;
  int trials = 0;
  int successes = 0;
  int set_down = 0;       // successes also set down standing at the place (trials.csv set_down)
  double area_mm2 = 0.0;  // successes * step_mm^2
  std::array<int, kNumOutcomes> outcome_counts{};  // indexed by TrialOutcome
  double mean_time_to_grasp_s = 0.0;  // over successes with a grasp time; NaN when none
  double mean_regrasps = 0.0;         // over all trials; NaN when none
  // over trials that are not sim faults (their physics is not trustworthy); NaN when none
  double peak_force_max_n = 0.0;
  double peak_force_median_n = 0.0;
  // safety: over trials that are not sim faults; NaN when none
  double peak_grip_force_max_n = 0.0;
  int command_violations = 0;  // summed over all trials
  int aim_assumed = 0;         // aimed closes that assumed the object (trials.csv aim_assumed)
  int aim_circle_limited = 0;  // aimed closes on a clamped or off-ray circle (trials.csv)
  // sim.wire_codecs: command fields saturated at the wire's range ends, summed over all trials
  // by hw::ClampKind, and the trials with any
  hw::ClampCounts wire_clamps;
  int wire_clamp_trials = 0;
  int sim_faults = 0;  // trials whose physics MuJoCo flagged (outcome sim_fault)
  // (warning name, trials) for the sim faults, by name: "mjWARN_BADQACC" from the fault text
  std::vector<std::pair<std::string, int>> sim_fault_warnings;
  int cells_expected = 0;    // grid cells
  bool complete = false;     // every grid cell has a trial
  int border_successes = 0;  // successes on the grid's outermost ring
  // the success set is surrounded by failed cells: no success on the border (the grid was wide
  // enough to measure the whole set)
  bool bounded = true;
  std::vector<GridCell> success_cells;  // sorted
  std::vector<GridCell> tried_cells;    // sorted
  // cells whose object started inside the hand (outcome inside_hand): not trials, in no area
  std::vector<GridCell> inside_hand_cells;  // sorted
  std::vector<GridCell> set_down_cells;     // sorted: the successes also set down standing
};

// num/den area increase in percent; valid only when both controllers ran and den's area > 0.
struct AreaIncrease {
  std::string key;  // e.g. "partial_over_baseline"
  std::string num, den;
  bool valid = false;
  double pct = 0.0;
  double paper_pct = 0.0;
};

struct StudySummary {
  StudyInfo info;
  double cell_area_mm2 = 0.0;
  std::vector<ControllerSummary> controllers;  // in StudyInfo's order
  std::vector<AreaIncrease> increases;         // partial/baseline, full/baseline, full/partial

  const ControllerSummary* find(const std::string& name) const;
};

// baseline < partial < full < any other controller (by name): the paper's left-to-right order.
bool controller_order_less(const std::string& a, const std::string& b);

// The paper's Fig. 6 areas [mm^2] (0 for a controller the paper does not have) and increases.
double paper_area_mm2(const std::string& controller);

// Sorts rows by (controller, cell) first, so the result does not depend on the order the trials
// finished in. Throws ConfigError for a repeated (controller, cell) or a cell outside the grid
// (a trials.csv left from another study).
StudySummary summarize_study(std::vector<TrialRecord> rows, const StudyInfo& info);
// The same study with "success" read as "set down": each controller's successes, cells and area
// those it also set down standing at the place (trials.csv set_down), and the increases of those.
StudySummary set_down_view(const StudySummary& summary);
// (Re)computes `summary.increases` from its controllers' areas.
void compute_increases(StudySummary& summary);

// Key order fixed (ordered_json); numbers rounded to fixed decimals; NaN and invalid increases
// are null. Same rows and info, in any order -> the same bytes.
nlohmann::ordered_json summary_to_json(const StudySummary& summary);

// Writes DIR/summary.json through a temporary file and a rename (never a torn file).
void write_summary_json(const StudySummary& summary, const std::string& dir);

// Our areas and increases beside the paper's.
void print_summary_table(std::FILE* out, const StudySummary& summary);

}  // namespace rg
