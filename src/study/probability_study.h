#pragma once
// The success-probability study (issue 18): the grid study repeated N times under seeded
// variation of what a real trial varies, so that each cell has a success probability with a
// Wilson interval and each controller an expected area, Sigma p x cell area, with an interval.
//
// Repeat r is a grid study in DIR/repeat_RR (study_sweep.h) with seed = seed + r, its own draw of
// the frictions (object-fingertip, object-table) uniform in their ranges, sensor noise, and
// per-trial placement and yaw jitter (scenario `variation.*`); its scenario.yaml records all of
// it. The repeats are independent draws of the whole study, so the expected area's interval is
// Student's t over the repeats' areas (it accounts for cells that vary together, as under a
// shared friction); the sum of the cells' Wilson bounds is written too, as a wider envelope.
// Writes DIR/prob_cells.csv, DIR/prob_summary.json and DIR/prob.{png,svg}.

#include <array>
#include <string>
#include <vector>

#include "results/confidence_interval.h"
#include "results/study_summary.h"
#include "scenario/scenario.h"
#include "study/grid_study.h"

namespace rg {

struct ProbabilityOptions {
  int repeats = 10;
  double tof_noise_std = 0.002;                        // [m] VL6180X-class ranging noise
  double force_noise_std = 0.05;                       // [N] per component
  double placement = 0.002;                            // [m] +- in x and y
  double yaw_deg = 15.0;                               // [deg] +-
  std::array<double, 2> finger_friction = {0.6, 1.0};  // object.friction (docs/grid-study.md range)
  std::array<double, 2> surface_friction = {0.3, 0.5};  // scene.surface_friction
  GridStudyOptions grid;  // controllers, jobs, progress; out_dir is the study's
};

struct CellProbability {
  int cell = 0, ix = 0, iy = 0;
  int trials = 0, successes = 0;
  double p = 0.0;
  Interval wilson;
};

struct ControllerProbability {
  std::string name;
  std::vector<CellProbability> cells;  // by cell index
  std::vector<double> repeat_areas_mm2;
  double expected_area_mm2 = 0.0;  // Sigma p x cell area
  Interval area_ci_mm2;            // t interval over the repeats
  Interval wilson_sum_mm2;         // Sigma of the cells' Wilson bounds x cell area
};

struct IncreaseProbability {
  std::string key, num, den;
  std::vector<double> repeat_pct;  // the repeats where den's area > 0
  double mean_pct = 0.0;
  Interval ci_pct;
  double paper_pct = 0.0;
  bool paper_inside = false;
};

struct ProbabilityReport {
  StudyInfo info;
  double cell_area_mm2 = 0.0;
  int repeats = 0;
  std::vector<ControllerProbability> controllers;
  std::vector<IncreaseProbability> increases;
  int trials_run = 0, trials_resumed = 0;
  double wall_s = 0.0;
};

// Throws ConfigError before anything runs for repeats < 1, a friction range outside the schema's
// or reversed, or a --out holding a plain grid study.
ProbabilityReport run_probability_study(const Scenario& scenario, const ProbabilityOptions& o);

// From the repeats' summaries alone (so it can be recomputed from their trials.csv).
ProbabilityReport summarize_probability(const std::vector<StudySummary>& repeats);

nlohmann::ordered_json probability_to_json(const ProbabilityReport& report,
                                           const ProbabilityOptions& options);
void print_probability_table(std::FILE* out, const ProbabilityReport& report);

}  // namespace rg
