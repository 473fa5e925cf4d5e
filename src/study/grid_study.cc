#include "study/grid_study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "core/output_path.h"
#include "results/figure_text.h"
#include "results/grid_figure.h"
#include "results/model_files_json.h"
#include "results/peak_memory.h"
#include "results/progress_bar.h"
#include "results/study_directory.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"
#include "study/adaptive_sweep.h"
#include "trial/grasp_trial.h"
#include "trial/start_clearance.h"

namespace rg {
namespace {

// whole cells inside [lo, hi] (an offset of 0, the nominal location, is always a cell)
int first_cell(double lo, double step) { return static_cast<int>(std::ceil(lo / step - 1e-9)); }
int last_cell(double hi, double step) { return static_cast<int>(std::floor(hi / step + 1e-9)); }

// docs/cli.md "Bad input": a study above this many trials needs --allow-large. Counted in doubles
// so an absurd grid.step cannot overflow the cell indices before it is refused.
constexpr double kMaxTrials = 100000;
constexpr double kMaxIndexedTrials = 1e9;

void check_study_size(const GridConfig& g, std::size_t controllers, bool allow_large) {
  const double nx =
      std::floor(g.x_range[1] / g.step + 1e-9) - std::ceil(g.x_range[0] / g.step - 1e-9) + 1;
  const double ny =
      std::floor(g.y_range[1] / g.step + 1e-9) - std::ceil(g.y_range[0] / g.step - 1e-9) + 1;
  const double trials = std::max(0.0, nx) * std::max(0.0, ny) * static_cast<double>(controllers);
  char n[32];
  std::snprintf(n, sizeof(n), "%.0f", trials);
  // trials.csv's cell index is an int: no flag runs a grid whose indices would not fit
  if (trials > kMaxIndexedTrials || nx > kMaxIndexedTrials || ny > kMaxIndexedTrials) {
    throw ConfigError(std::string("grid.step: ") + n + " trials (or cells along one axis) is " +
                      "above 1e9, more than trials.csv can index; fix: a coarser grid.step or " +
                      "smaller ranges");
  }
  if (trials > kMaxTrials && !allow_large) {
    throw ConfigError(std::string("grid.step: ") + n + " trials (grid.x_range x grid.y_range / " +
                      "grid.step, per controller) is above the limit of 100000; fix: a coarser " +
                      "grid.step, smaller ranges, or --allow-large");
  }
}

// The row of a cell that is not a trial (trial/start_clearance.h): nothing ran, the object
// stayed where it was put.
TrialResult inside_hand_result(ControllerKind kind, const GridCellSpec& cell,
                               const GraspTrialRunner& runner) {
  TrialResult r;
  TrialRecord& rec = r.record;
  rec.controller = to_string(kind);
  rec.dx_mm = cell.dx * 1e3;
  rec.dy_mm = cell.dy * 1e3;
  rec.outcome = TrialOutcome::kInsideHand;
  rec.trigger = "none";
  rec.obj_start_x_mm = rec.obj_end_x_mm = (runner.goal().target[0] + cell.dx) * 1e3;
  rec.obj_start_y_mm = rec.obj_end_y_mm = (runner.goal().target[1] + cell.dy) * 1e3;
  rec.obj_end_z_mm = runner.goal().target[2] * 1e3;
  rec.place_error_mm = std::hypot(rec.obj_end_x_mm - runner.goal().place[0] * 1e3,
                                  rec.obj_end_y_mm - runner.goal().place[1] * 1e3);
  rec.stop = "not_run";
  return r;
}

}  // namespace

void write_grid_study_outputs(const StudySummary& summary, const Scenario& s,
                              const std::string& dir) {
  write_summary_json(summary, dir);
  GridFigureOptions figure;
  const double depth_mm = s.task.grasp_depth * 1e3;
  const double base_mm = PlatformGeometry{}.finger.base_half_spacing * 1e3;
  figure.finger_bases_mm = {{-depth_mm, base_mm}, {-depth_mm, -base_mm}};
  figure.set_down_row = true;
  figure.caption = format_number("approach %.0f mm", s.task.approach_distance * 1e3) +
                   (s.task.start_at_pregrasp ? " from rest" : " after the transit");
  write_grid_figure(summary, figure, dir);
}

GridCells::GridCells(const GridConfig& g)
    : step_(g.step),
      ix0_(first_cell(g.x_range[0], g.step)),
      iy0_(first_cell(g.y_range[0], g.step)) {
  const int nx = last_cell(g.x_range[1], g.step) - ix0_ + 1;
  const int ny = last_cell(g.y_range[1], g.step) - iy0_ + 1;
  nx_ = nx > 0 ? static_cast<std::size_t>(nx) : 0;
  ny_ = ny > 0 ? static_cast<std::size_t>(ny) : 0;
}

GridCellSpec GridCells::at(std::size_t cell) const {
  const int ix = ix0_ + static_cast<int>(cell % nx_);
  const int iy = iy0_ + static_cast<int>(cell / nx_);
  return {static_cast<int>(cell), ix, iy, ix * step_, iy * step_};
}

bool GridCells::find(int ix, int iy, GridCellSpec* out) const {
  const long dx = static_cast<long>(ix) - ix0_, dy = static_cast<long>(iy) - iy0_;
  if (dx < 0 || dy < 0 || static_cast<std::size_t>(dx) >= nx_ ||
      static_cast<std::size_t>(dy) >= ny_) {
    return false;
  }
  *out = at(static_cast<std::size_t>(dy) * nx_ + static_cast<std::size_t>(dx));
  return true;
}

StudyInfo grid_study_info(const Scenario& s, const std::string& scenario_name,
                          const std::vector<std::string>& controllers) {
  StudyInfo info;
  info.scenario = scenario_name;
  info.seed = s.seed;
  info.step_mm = s.grid.step * 1e3;
  info.ix_min = first_cell(s.grid.x_range[0], s.grid.step);
  info.ix_max = last_cell(s.grid.x_range[1], s.grid.step);
  info.iy_min = first_cell(s.grid.y_range[0], s.grid.step);
  info.iy_max = last_cell(s.grid.y_range[1], s.grid.step);
  info.nominal_x_m = s.task.target_xy[0];
  info.nominal_y_m = s.task.target_xy[1];
  info.controllers = controllers;
  return info;
}

namespace {

// The controllers of a study in its fixed order (baseline, partial, full, then any added ones), so
// shards and single runs agree.
struct StudyControllers {
  std::vector<std::string> names;
  std::vector<ControllerKind> kinds;
};

StudyControllers study_controllers(const Scenario& s, const GridStudyOptions& o) {
  StudyControllers c;
  c.names = o.controllers.empty() ? s.grid.controllers : o.controllers;
  if (c.names.empty()) throw ConfigError("grid.controllers: no controller to run");
  std::stable_sort(c.names.begin(), c.names.end(), controller_order_less);
  const std::string flag = o.controllers.empty() ? "grid.controllers" : "--controllers";
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    if (i > 0 && c.names[i] == c.names[i - 1]) {
      throw ConfigError(flag + ": controller '" + c.names[i] +
                        "' is named twice; fix: name each controller once");
    }
    c.kinds.push_back(controller_kind(c.names[i]));
  }
  return c;
}

void check_study_options(const Scenario& s, const GridStudyOptions& o, std::size_t controllers) {
  check_study_size(s.grid, controllers, o.allow_large);
  if (o.adaptive && o.shard_count > 1) {
    throw ConfigError(
        "--adaptive with --shard: an adaptive sweep's next cells depend on the "
        "outcomes of the last, so it cannot be split; fix: drop one of the two");
  }
}

// The rows trials.csv already holds: not run again; a resumed adaptive sweep grows from them.
struct ResumedTrials {
  std::set<std::pair<std::string, int>> finished;               // (controller, cell)
  std::map<std::pair<std::string, std::size_t>, bool> success;  // (controller, cell) -> success
  bool has(const std::string& controller, int cell) const {
    return finished.count({controller, cell}) != 0;
  }
};

ResumedTrials resumed_trials(const std::vector<TrialRecord>& rows) {
  ResumedTrials r;
  for (const TrialRecord& row : rows) {
    r.finished.insert({row.controller, row.cell});
    r.success[{row.controller, static_cast<std::size_t>(row.cell)}] = row.success;
  }
  return r;
}

// The study's trials in their fixed order are (controller k, cell c) at index k * cells + c; a
// shard's are the indices shard_index + m * shard_count, made from m when a worker takes it, so
// nothing is allocated per trial before the first one runs.
struct ShardSlice {
  std::size_t index = 0, count = 1;
  std::size_t mine = 0;     // this shard's trials
  std::size_t resumed = 0;  // of them, found in trials.csv
  std::size_t study_index(std::size_t m) const { return index + m * count; }
};

ShardSlice shard_slice(const GridStudyOptions& o, const StudyControllers& c, std::size_t n_cells,
                       const ResumedTrials& resumed) {
  ShardSlice slice;
  slice.index = static_cast<std::size_t>(o.shard_index);
  slice.count = static_cast<std::size_t>(o.shard_count);
  const std::size_t n_all = c.kinds.size() * n_cells;
  slice.mine = n_all > slice.index ? (n_all - slice.index - 1) / slice.count + 1 : 0;
  for (const auto& [controller, cell] : resumed.finished) {
    const auto k = std::find(c.names.begin(), c.names.end(), controller) - c.names.begin();
    const std::size_t index =
        static_cast<std::size_t>(k) * n_cells + static_cast<std::size_t>(cell);
    slice.resumed += k < static_cast<long>(c.names.size()) && index % slice.count == slice.index;
  }
  return slice;
}

ProgressBar::Mode progress_mode(const GridStudyOptions& o) {
  return o.progress ? ProgressBar::Mode::kAuto : ProgressBar::Mode::kSilent;
}

// Runs batches of a study's trials on `jobs` threads. Workers take a batch's trials in order;
// finished rows wait in `pending` (an empty entry for a trial found in trials.csv) until every
// earlier one is written, so trials.csv has the same order for any number of jobs. The
// exhaustive sweep is one batch (this shard's trials), the adaptive sweep one batch per wave.
class TrialBatches {
 public:
  TrialBatches(const Scenario& s, const GridStudyOptions& o, const GridCells& cells,
               const StudyControllers& controllers, const ResumedTrials& resumed,
               StudyDirectory& study, const mjModel* model)
      : s_(s),
        o_(o),
        cells_(cells),
        controllers_(controllers),
        resumed_(resumed),
        study_(study),
        model_(model),
        runner_(model, s) {}

  void run(std::size_t n_batch, const std::function<std::size_t(std::size_t)>& index_of,
           ProgressBar& progress) {
    Batch batch(n_batch, index_of, progress);
    // any failure of a worker (a trial, claiming the directory, appending a row) ends the batch
    // and is rethrown on the calling thread: an exception escaping a thread aborts the process
    auto worker = [&] {
      try {
        work(batch);
      } catch (...) {
        fail(batch);
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::max(1, o_.jobs); ++j) threads.emplace_back(worker);
    for (auto& th : threads) th.join();
    progress.finish();
    if (batch.failure) std::rethrow_exception(batch.failure);
  }

  // the success of a trial run now (only the adaptive sweep keeps them), else of the resumed row
  bool succeeded(std::size_t index) const {
    const auto it = succeeded_.find(index);
    if (it != succeeded_.end()) return it->second;
    const std::size_t n = cells_.size();
    return resumed_.success.at({controllers_.names[index / n], index % n});
  }
  int trials_run() const { return trials_run_; }
  double simulated() const { return simulated_; }

 private:
  struct Batch {
    Batch(std::size_t n, const std::function<std::size_t(std::size_t)>& index, ProgressBar& bar)
        : size(n), index_of(index), progress(bar) {}
    std::size_t size;
    const std::function<std::size_t(std::size_t)>& index_of;
    ProgressBar& progress;
    std::atomic<std::size_t> next{0};
    std::map<std::size_t, std::optional<TrialRecord>> pending;
    std::size_t next_to_write = 0;
    std::exception_ptr failure;
  };

  void work(Batch& b) {
    StartClearance clearance(model_, s_, runner_.start_q());
    for (std::size_t m = b.next++; m < b.size; m = b.next++) {
      const std::size_t index = b.index_of(m);
      std::optional<TrialResult> result;
      try {
        result = run_trial(clearance, index);
      } catch (...) {
        fail(b);
        return;
      }
      commit(b, m, index, std::move(result));
    }
  }

  // the trial at `index`, or nothing when trials.csv has it; a cell whose object starts inside
  // the hand is not a trial: a row, not run
  std::optional<TrialResult> run_trial(StartClearance& clearance, std::size_t index) const {
    const std::size_t k = index / cells_.size();
    const GridCellSpec cell = cells_.at(index % cells_.size());
    if (resumed_.has(controllers_.names[k], cell.cell)) return std::nullopt;
    const ControllerKind kind = controllers_.kinds[k];
    TrialResult result =
        clearance.inside_hand(kind, {cell.dx, cell.dy})
            ? inside_hand_result(kind, cell, runner_)
            : runner_.run(kind, {cell.dx, cell.dy}, trial_seed(s_.seed, kind, cell.cell));
    result.record.cell = cell.cell;
    result.record.ix = cell.ix;
    result.record.iy = cell.iy;
    return result;
  }

  // rows are appended in the batch's order; the directory is claimed at the first row
  void commit(Batch& b, std::size_t m, std::size_t index, std::optional<TrialResult> result) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool ran = result.has_value();
    if (ran) {
      simulated_ += result->simulated;
      ++trials_run_;
      if (o_.adaptive) succeeded_[index] = result->record.success;
    }
    b.pending.emplace(m,
                      ran ? std::optional<TrialRecord>(std::move(result->record)) : std::nullopt);
    while (!b.pending.empty() && b.pending.begin()->first == b.next_to_write) {
      if (b.pending.begin()->second) {
        if (!writer_) {
          study_.claim();
          writer_ = std::make_unique<TrialCsvWriter>(o_.out_dir);
        }
        writer_->append(*b.pending.begin()->second);
      }
      b.pending.erase(b.pending.begin());
      ++b.next_to_write;
    }
    if (ran) b.progress.advance(1, controllers_.names[index / cells_.size()]);
  }

  void fail(Batch& b) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!b.failure) b.failure = std::current_exception();
    b.next = b.size;
  }

  const Scenario& s_;
  const GridStudyOptions& o_;
  const GridCells& cells_;
  const StudyControllers& controllers_;
  const ResumedTrials& resumed_;
  StudyDirectory& study_;
  const mjModel* model_;
  const GraspTrialRunner runner_;
  std::mutex mutex_;
  std::unique_ptr<TrialCsvWriter> writer_;  // opened with the claim, at the first row
  std::map<std::size_t, bool> succeeded_;   // trial index -> success, of the trials run now
  double simulated_ = 0.0;
  int trials_run_ = 0;
};

void run_exhaustive(TrialBatches& batches, const ShardSlice& slice, const GridStudyOptions& o) {
  ProgressBar progress(slice.mine, o.progress_label, slice.resumed, stderr, progress_mode(o));
  batches.run(
      slice.mine, [&](std::size_t m) { return slice.study_index(m); }, progress);
}

// one flood per controller; a wave runs every controller's next cells as one batch
std::vector<GridStudyReport::AdaptiveCount> run_adaptive(TrialBatches& batches,
                                                         const GridCells& cells,
                                                         const StudyControllers& c,
                                                         const ResumedTrials& resumed,
                                                         const GridStudyOptions& o) {
  const std::size_t n_cells = cells.size();
  std::vector<AdaptiveFlood> floods;
  for (std::size_t k = 0; k < c.kinds.size(); ++k) floods.emplace_back(cells);
  for (int wave = 1;; ++wave) {
    std::vector<std::size_t> batch;
    for (std::size_t k = 0; k < floods.size(); ++k) {
      for (std::size_t cell : floods[k].next_wave()) batch.push_back(k * n_cells + cell);
    }
    if (batch.empty()) break;
    std::size_t known = 0;
    for (std::size_t index : batch) {
      known += resumed.has(c.names[index / n_cells], static_cast<int>(index % n_cells));
    }
    ProgressBar progress(batch.size(), o.progress_label + " wave " + std::to_string(wave), known,
                         stderr, progress_mode(o));
    batches.run(
        batch.size(), [&](std::size_t m) { return batch[m]; }, progress);
    for (std::size_t index : batch) {
      floods[index / n_cells].record(index % n_cells, batches.succeeded(index));
    }
  }
  std::vector<GridStudyReport::AdaptiveCount> coverage;
  for (std::size_t k = 0; k < floods.size(); ++k) {
    coverage.push_back({c.names[k], floods[k].evaluated(), n_cells, floods[k].waves()});
  }
  return coverage;
}

}  // namespace

// The stages of a study: which controllers and cells, what trials.csv already has, this shard's
// trials, then the trials (every cell, or the adaptive waves), then the summary and the figure.
GridStudyReport run_grid_study(const Scenario& s, const GridStudyOptions& o) {
  const StudyControllers controllers = study_controllers(s, o);
  check_study_options(s, o, controllers.names.size());
  const GridCells cells(s.grid);
  StudyInfo info = grid_study_info(s, o.scenario_name, controllers.names);

  // validate then claim: nothing is written until the first trial is
  StudyDirectory study(o.out_dir, scenario_to_yaml(s), info);
  const ResumedTrials resumed = resumed_trials(study.rows());
  const ShardSlice slice = shard_slice(o, controllers, cells.size(), resumed);

  GridStudyReport report;
  report.trials_resumed = static_cast<int>(resumed.finished.size());
  const ModelPtr model = build_model(s, &info.model_files);
  TrialBatches batches(s, o, cells, controllers, resumed, study, model.get());
  const auto t0 = std::chrono::steady_clock::now();
  if (o.adaptive) {
    report.adaptive = run_adaptive(batches, cells, controllers, resumed, o);
  } else {
    run_exhaustive(batches, slice, o);
  }
  study.claim();  // no trial left to run: the outputs still belong to this study

  report.trials_run = batches.trials_run();
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.simulated_s = batches.simulated();
  const std::string csv = (std::filesystem::path(o.out_dir) / "trials.csv").string();
  report.summary = summarize_study(read_trials_csv(csv), info);
  write_grid_study_outputs(report.summary, s, o.out_dir);
  return report;
}

void print_speed_report(std::FILE* out, const GridStudyReport& r, int jobs) {
  if (r.trials_run == 0 || r.wall_s <= 0) {
    std::fprintf(out, "speed: no trial run now (%d resumed from trials.csv)\n", r.trials_resumed);
    return;
  }
  const double sim_rate = r.simulated_s / r.wall_s;
  std::fprintf(out,
               "speed: %d trials in %.1f s wall (%d resumed): %.2f trials/s, %.1f simulated s "
               "per wall s (%.1f per core, %d jobs)\n",
               r.trials_run, r.wall_s, r.trials_resumed, r.trials_run / r.wall_s, sim_rate,
               sim_rate / std::max(1, jobs), std::max(1, jobs));
  std::fprintf(out, "memory: %.1f MB peak resident (whole process, getrusage)\n",
               peak_resident_mb());
}

}  // namespace rg
