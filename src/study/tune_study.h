#pragma once
// Tuned reflexes (issue 18): Table I's thresholds and stiffnesses optimised for one controller's
// success area with a derivative-free optimiser of NLopt (BOBYQA or CRS2), on the coarse grid, a
// budget of trials. The paper says its thresholds were "all experimentally tuned"; this tunes them
// in simulation and writes the best as a scenario file (DIR/tuned.yaml) that `grid` runs.
//
// Each parameter is searched in log scale inside [v / f, v * f] around the scenario's value v
// (f = 10 for the field stiffnesses K_*, --range-factor otherwise), clipped to the key's range in
// the schema; values are rounded to 4 significant digits, so tuned.yaml reproduces the evaluated
// scenario exactly. The area is a step function of the parameters (whole cells): BOBYQA's first
// 2n + 1 points are a coordinate scan around Table I, CRS2 a seeded random search; either way
// only a strictly larger area replaces the best, so Table I (evaluated first) stays the best
// unless something beats it on the tuning grid.
//
// Evaluation k is a grid study in DIR/evals/eval_KKK (study_sweep.h). The optimiser is
// deterministic (CRS2 seeded from the scenario's seed), so a killed run resumes: its evaluations
// are found finished. Writes DIR/tune.csv, DIR/tune.json, DIR/tuned.yaml, DIR/tune.{png,svg}.

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "study/grid_study.h"

namespace rg {

// Table I's keys: field thresholds and stiffnesses, trigger and evaluation thresholds.
const std::vector<std::string>& table_one_keys();

struct TuneOptions {
  std::vector<std::string> params;   // scenario keys; empty: table_one_keys()
  int budget = 0;                    // trials (evaluations x cells)
  std::string algorithm = "bobyqa";  // bobyqa | crs2
  double range_factor = 2.0;
  std::string controller = "full";
  double output_step = 0.0125;  // [m] grid.step written to tuned.yaml (the scenario's own)
  GridStudyOptions grid;        // jobs, progress; out_dir is the study's
};

struct TuneParam {
  std::string key;
  double start = 0.0, lo = 0.0, hi = 0.0;
};

struct TuneEval {
  std::string variant;
  std::vector<double> values;
  double area_mm2 = 0.0;
  int successes = 0;
};

struct TuneReport {
  std::vector<TuneParam> params;
  std::vector<TuneEval> evals;  // in the order run; evals[0] is the scenario's own values
  int best = 0;                 // index into evals
  int trials_per_eval = 0;
  int trials_run = 0, trials_resumed = 0;
  double wall_s = 0.0;
  std::string stop_reason;
};

// Throws ConfigError before anything runs for an unknown or non-number key, a value of 0 (no log
// range), a budget below one evaluation, an unknown algorithm, or a --out holding a grid study.
TuneReport run_tune_study(const Scenario& scenario, const TuneOptions& options);

void print_tune_report(std::FILE* out, const TuneReport& report);

}  // namespace rg
