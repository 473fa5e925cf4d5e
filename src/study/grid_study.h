#pragma once
// The 12.5 mm grid study of Sec. V-A and Fig. 6: every trial commands the same nominal grasp
// location while the object is displaced on a grid in world x/y; each controller runs every cell.
//
// Trials run on `jobs` threads (one mjData each, one shared mjModel). Rows reach DIR/trials.csv in
// the study's fixed order (controller, then cell) as soon as they and every earlier trial are
// done, so the file is the same for any --jobs and a killed study resumes where it stopped: rows
// already in the file are not run again. DIR/scenario.yaml records the effective scenario; a
// resume against a different one is refused.

#include <string>
#include <vector>

#include "results/study_summary.h"
#include "scenario/scenario.h"

namespace rg {

struct GridStudyOptions {
  std::string scenario_name;             // for the summary (the file the user gave)
  std::vector<std::string> controllers;  // empty: the scenario's grid.controllers
  int jobs = 1;
  std::string out_dir;
  bool progress = true;  // a progress line on stderr
  // --shard K/N: run only the study's trials whose index in its fixed order is K modulo N, so N
  // machines split one study; `merge_grid_studies` (study/grid_shards.h) joins their directories
  int shard_index = 0;
  int shard_count = 1;
  bool allow_large = false;  // --allow-large: run a study above the trial limit (grid_study.cc)
  std::string progress_label = "grid";  // the progress line's label (a sweep names its point)
  // --adaptive: grow each success set from the nominal cell (adaptive_sweep.h) instead of
  // running every cell; not with --shard (its waves depend on the outcomes of the last)
  bool adaptive = false;
};

struct GridCellSpec {
  int cell = 0;
  int ix = 0, iy = 0;
  double dx = 0.0, dy = 0.0;  // [m]
};

struct GridStudyReport {
  StudySummary summary;
  int trials_run = 0;      // in this invocation (a resumed study skips finished ones)
  int trials_resumed = 0;  // found finished in trials.csv
  double wall_s = 0.0;
  double simulated_s = 0.0;  // of the trials run now
  // --adaptive: per controller, the cells it evaluated (run now or found in trials.csv) of the
  // grid's, and in how many waves
  struct AdaptiveCount {
    std::string controller;
    std::size_t evaluated = 0, cells = 0;
    int waves = 0;
  };
  std::vector<AdaptiveCount> adaptive;
};

// The grid's cells by index (world y outer, x inner), computed on demand: a study of millions
// of cells allocates nothing per cell before its first trial.
class GridCells {
 public:
  // (the study's size is checked before: check_study_size bounds the indices)
  explicit GridCells(const GridConfig& grid);
  std::size_t size() const { return nx_ * ny_; }
  GridCellSpec at(std::size_t cell) const;  // cell < size()
  // the cell at grid indices (ix, iy); false outside the grid
  bool find(int ix, int iy, GridCellSpec* out) const;

 private:
  double step_ = 0.0;
  int ix0_ = 0, iy0_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
};

StudyInfo grid_study_info(const Scenario& s, const std::string& scenario_name,
                          const std::vector<std::string>& controllers);
// Throws ConfigError for bad input (an unknown controller, a DIR holding another study).
GridStudyReport run_grid_study(const Scenario& scenario, const GridStudyOptions& options);
// The study's summary.json and figure (the finger bases, the approach in the caption) in `dir`.
void write_grid_study_outputs(const StudySummary& summary, const Scenario& s,
                              const std::string& dir);
// The study's speed and the process's peak memory, for the terminal (never in summary.json:
// results stay byte-identical).
void print_speed_report(std::FILE* out, const GridStudyReport& report, int jobs);

}  // namespace rg
