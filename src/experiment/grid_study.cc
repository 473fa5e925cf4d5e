#include "experiment/grid_study.h"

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
#include "experiment/adaptive_sweep.h"
#include "experiment/figure_text.h"
#include "experiment/grasp_trial.h"
#include "experiment/grid_figure.h"
#include "experiment/model_files_json.h"
#include "experiment/peak_memory.h"
#include "experiment/progress_bar.h"
#include "experiment/start_clearance.h"
#include "experiment/study_directory.h"
#include "experiment/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"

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

std::string slurp_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read (is it a study directory?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool same_model_files(const std::vector<ModelFileEntry>& a, const std::vector<ModelFileEntry>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.path == y.path && x.bytes == y.bytes && x.fnv1a64 == y.fnv1a64;
  });
}

// The row of a cell that is not a trial (experiment/start_clearance.h): nothing ran, the object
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

void write_study_outputs(const StudySummary& summary, const Scenario& s, const std::string& dir) {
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

}  // namespace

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

GridStudyReport run_grid_study(const Scenario& s, const GridStudyOptions& o) {
  const std::vector<std::string> controllers =
      o.controllers.empty() ? s.grid.controllers : o.controllers;
  if (controllers.empty()) throw ConfigError("grid.controllers: no controller to run");
  // the study's fixed order: baseline, partial, full (so shards and single runs agree)
  std::vector<std::string> ordered = controllers;
  std::stable_sort(ordered.begin(), ordered.end(), controller_order_less);
  std::vector<ControllerKind> kinds;
  for (const auto& c : ordered) kinds.push_back(controller_kind(c));
  const std::string flag = o.controllers.empty() ? "grid.controllers" : "--controllers";
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    if (i > 0 && ordered[i] == ordered[i - 1]) {
      throw ConfigError(flag + ": controller '" + ordered[i] +
                        "' is named twice; fix: name each controller once");
    }
  }
  check_study_size(s.grid, ordered.size(), o.allow_large);
  if (o.adaptive && o.shard_count > 1) {
    throw ConfigError(
        "--adaptive with --shard: an adaptive sweep's next cells depend on the "
        "outcomes of the last, so it cannot be split; fix: drop one of the two");
  }
  const GridCells cells(s.grid);
  StudyInfo info = grid_study_info(s, o.scenario_name, ordered);

  // validate then claim: nothing is written until the first trial is
  StudyDirectory study(o.out_dir, scenario_to_yaml(s), info);
  const std::string csv = (std::filesystem::path(o.out_dir) / "trials.csv").string();
  std::set<std::pair<std::string, int>> finished;
  // (controller, cell) -> success of the rows already there: a resumed adaptive sweep grows from
  // them
  std::map<std::pair<std::string, std::size_t>, bool> resumed_success;
  for (const TrialRecord& r : study.rows()) {
    finished.insert({r.controller, r.cell});
    resumed_success[{r.controller, static_cast<std::size_t>(r.cell)}] = r.success;
  }
  std::map<std::size_t, bool> succeeded;  // trial index -> success, of the trials run now

  // The study's trials in their fixed order are (controller k, cell c) at index k * cells + c;
  // this shard's are the indices shard_index + m * shard_count, made from m when a worker takes
  // it, so nothing is allocated per trial before the first one runs.
  const std::size_t n_cells = cells.size();
  const std::size_t n_all = kinds.size() * n_cells;
  const auto shard_index = static_cast<std::size_t>(o.shard_index);
  const auto shard_count = static_cast<std::size_t>(o.shard_count);
  const std::size_t n_mine = n_all > shard_index ? (n_all - shard_index - 1) / shard_count + 1 : 0;
  std::size_t resumed_mine = 0;
  for (const auto& [controller, cell] : finished) {
    const auto k = std::find(ordered.begin(), ordered.end(), controller) - ordered.begin();
    const std::size_t index =
        static_cast<std::size_t>(k) * n_cells + static_cast<std::size_t>(cell);
    resumed_mine += k < static_cast<long>(ordered.size()) && index % shard_count == shard_index;
  }

  GridStudyReport report;
  report.trials_resumed = static_cast<int>(finished.size());
  const ModelPtr model = build_model(s, &info.model_files);
  const GraspTrialRunner runner(model.get(), s);
  std::unique_ptr<TrialCsvWriter> writer;  // opened with the claim, at the first row
  // workers take a batch's trials in order; finished rows wait in `pending` (an empty entry for
  // a trial found in trials.csv) until every earlier one is written, so trials.csv has the same
  // order for any number of jobs. The exhaustive sweep is one batch (this shard's trials), the
  // adaptive sweep one batch per wave.
  std::mutex mutex;
  double simulated = 0.0;
  int trials_run = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto run_batch = [&](std::size_t n_batch, const std::function<std::size_t(std::size_t)>& index_of,
                       ProgressBar& progress) {
    std::atomic<std::size_t> next{0};
    std::map<std::size_t, std::optional<TrialRecord>> pending;
    std::size_t next_to_write = 0;
    std::exception_ptr failure;
    auto work = [&] {
      StartClearance clearance(model.get(), s, runner.start_q());
      for (std::size_t m = next++; m < n_batch; m = next++) {
        const std::size_t index = index_of(m);
        const std::size_t k = index / n_cells;
        const GridCellSpec cell = cells.at(index % n_cells);
        std::optional<TrialRecord> row;
        double trial_simulated = 0.0;
        if (!finished.count({ordered[k], cell.cell})) {
          try {
            // a cell whose object starts inside the hand is not a trial: a row, not run
            TrialResult result = clearance.inside_hand(kinds[k], {cell.dx, cell.dy})
                                     ? inside_hand_result(kinds[k], cell, runner)
                                     : runner.run(kinds[k], {cell.dx, cell.dy},
                                                  trial_seed(s.seed, kinds[k], cell.cell));
            result.record.cell = cell.cell;
            result.record.ix = cell.ix;
            result.record.iy = cell.iy;
            trial_simulated = result.simulated;
            row = std::move(result.record);
          } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!failure) failure = std::current_exception();
            next = n_batch;
            return;
          }
        }
        std::lock_guard<std::mutex> lock(mutex);
        simulated += trial_simulated;
        trials_run += row.has_value();
        const bool ran = row.has_value();
        // only the adaptive sweep reads outcomes back: an exhaustive study keeps nothing per trial
        if (ran && o.adaptive) succeeded[index] = row->success;
        pending.emplace(m, std::move(row));
        while (!pending.empty() && pending.begin()->first == next_to_write) {
          if (pending.begin()->second) {
            if (!writer) {
              study.claim();
              writer = std::make_unique<TrialCsvWriter>(o.out_dir);
            }
            writer->append(*pending.begin()->second);
          }
          pending.erase(pending.begin());
          ++next_to_write;
        }
        if (ran) progress.advance(1, ordered[k]);
      }
    };
    // any failure of a worker (a trial, claiming the directory, appending a row) ends the batch
    // and is rethrown on the calling thread: an exception escaping a thread aborts the process
    auto worker = [&] {
      try {
        work();
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = n_batch;
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
    for (auto& th : threads) th.join();
    progress.finish();
    if (failure) std::rethrow_exception(failure);
  };
  if (!o.adaptive) {
    ProgressBar progress(n_mine, o.progress_label, resumed_mine, stderr,
                         o.progress ? ProgressBar::Mode::kAuto : ProgressBar::Mode::kSilent);
    run_batch(
        n_mine, [&](std::size_t m) { return shard_index + m * shard_count; }, progress);
  } else {
    // one flood per controller; a wave runs every controller's next cells as one batch
    std::vector<AdaptiveFlood> floods;
    for (std::size_t k = 0; k < kinds.size(); ++k) floods.emplace_back(cells);
    for (int wave = 1;; ++wave) {
      std::vector<std::size_t> batch;
      for (std::size_t k = 0; k < floods.size(); ++k) {
        for (std::size_t c : floods[k].next_wave()) batch.push_back(k * n_cells + c);
      }
      if (batch.empty()) break;
      std::size_t known = 0;
      for (std::size_t index : batch) {
        known += finished.count({ordered[index / n_cells], static_cast<int>(index % n_cells)});
      }
      ProgressBar progress(batch.size(), o.progress_label + " wave " + std::to_string(wave), known,
                           stderr,
                           o.progress ? ProgressBar::Mode::kAuto : ProgressBar::Mode::kSilent);
      run_batch(
          batch.size(), [&](std::size_t m) { return batch[m]; }, progress);
      for (std::size_t index : batch) {
        const std::size_t k = index / n_cells, c = index % n_cells;
        const auto it = succeeded.find(index);
        floods[k].record(c,
                         it != succeeded.end() ? it->second : resumed_success.at({ordered[k], c}));
      }
    }
    for (std::size_t k = 0; k < floods.size(); ++k) {
      report.adaptive.push_back({ordered[k], floods[k].evaluated(), n_cells, floods[k].waves()});
    }
  }
  study.claim();  // no trial left to run: the outputs still belong to this study

  report.trials_run = trials_run;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.simulated_s = simulated;

  report.summary = summarize_study(read_trials_csv(csv), info);
  write_study_outputs(report.summary, s, o.out_dir);
  return report;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int k = -1, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> k >> slash >> n) || slash != '/' || n < 1 || k < 0 || k >= n || !in.eof()) {
    throw ConfigError("--shard " + text + ": expected K/N with 0 <= K < N, e.g. --shard 0/4");
  }
  return {k, n};
}

StudySummary merge_grid_studies(const std::vector<std::string>& shard_dirs,
                                const std::string& out_dir) {
  namespace fs = std::filesystem;
  if (shard_dirs.empty()) throw ConfigError("merge: give the shard directories to join");
  check_output_dir(out_dir, "merge --out");
  for (const auto& dir : shard_dirs) {
    std::error_code ec;
    if (fs::equivalent(dir, out_dir, ec)) {
      throw ConfigError("merge --out " + out_dir + ": is also a shard given to merge (" + dir +
                        "); fix: give a new directory to --out");
    }
  }
  const std::string effective = slurp_file((fs::path(shard_dirs[0]) / "scenario.yaml").string());
  std::vector<TrialRecord> rows;
  std::string scenario_name;
  std::vector<std::string> controllers;
  std::vector<ModelFileEntry> model_files;
  std::map<std::pair<std::string, int>, std::string> row_shard;  // (controller, cell) -> shard
  for (const auto& dir : shard_dirs) {
    const fs::path yaml = fs::path(dir) / "scenario.yaml";
    if (slurp_file(yaml.string()) != effective) {
      throw ConfigError(yaml.string() + ": a different scenario than " + shard_dirs[0] +
                        "; merge only the shards of one study");
    }
    const fs::path summary = fs::path(dir) / "summary.json";
    const auto json = nlohmann::json::parse(slurp_file(summary.string()), nullptr, false);
    if (json.is_discarded() || !json.is_object() || !json.contains("scenario") ||
        !json["scenario"].is_string() || !json.contains("controllers") ||
        !json["controllers"].is_object()) {
      throw ConfigError(summary.string() +
                        ": missing, corrupt or of the wrong shape (a string \"scenario\", an "
                        "object \"controllers\"); fix: re-run that shard");
    }
    scenario_name = json["scenario"].get<std::string>();
    // the shards ran one model: the same files, byte for byte (by their hash)
    std::vector<ModelFileEntry> files = model_files_from_json(json, summary.string());
    if (dir != shard_dirs[0] && !same_model_files(files, model_files)) {
      throw ConfigError(summary.string() + ": its \"model_files\" differ from " + shard_dirs[0] +
                        "'s (the shards read different model files); fix: run every shard on the " +
                        "same model files");
    }
    model_files = std::move(files);
    // every shard's summary names all the study's controllers, even those it ran no trial of
    for (const auto& [name, value] : json["controllers"].items()) {
      (void)value;
      if (std::find(controllers.begin(), controllers.end(), name) == controllers.end()) {
        controllers.push_back(name);
      }
    }
    const std::string csv = (fs::path(dir) / "trials.csv").string();
    for (TrialRecord& r : read_trials_csv(csv)) {
      // overlapping shards: name both, so the fix is clear
      const auto [at, fresh] = row_shard.emplace(std::make_pair(r.controller, r.cell), dir);
      if (!fresh && at->second == dir) {
        throw ConfigError(csv + ": controller " + r.controller + " cell " + std::to_string(r.cell) +
                          " appears twice; fix: delete one of the rows " +
                          "or re-run that shard (grid --shard K/N)");
      }
      if (!fresh) {
        throw ConfigError("merge: controller " + r.controller + " cell " + std::to_string(r.cell) +
                          " is in both " + at->second + " and " + dir +
                          " (overlapping shards); fix: give each shard of the study once");
      }
      rows.push_back(std::move(r));
    }
  }
  const Scenario s = parse_scenario(effective, shard_dirs[0] + "/scenario.yaml");
  for (const auto& r : rows) {
    if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end()) {
      controllers.push_back(r.controller);
    }
  }
  for (const std::string& c : controllers) controller_kind(c);  // an unknown name is refused
  std::stable_sort(controllers.begin(), controllers.end(), controller_order_less);
  StudyInfo info = grid_study_info(s, scenario_name, controllers);
  info.model_files = model_files;
  for (const auto& r : rows) {
    check_row_cell(r, info,
                   row_shard.at({r.controller, r.cell}) + "/trials.csv: controller '" +
                       r.controller + "' cell " + std::to_string(r.cell),
                   "re-run that shard (grid --shard K/N)");
  }
  // duplicates (overlapping shards) are refused here; missing cells show as incomplete
  StudySummary summary = summarize_study(rows, info);
  for (const auto& c : summary.controllers) {
    if (!c.complete) {
      throw ConfigError("merge: controller " + c.name + " has " + std::to_string(c.trials) +
                        " of " + std::to_string(c.cells_expected) +
                        " trials; fix: add the missing shard or finish it (grid --shard K/N)");
    }
  }
  std::sort(rows.begin(), rows.end(), [](const TrialRecord& a, const TrialRecord& b) {
    if (a.controller != b.controller) return controller_order_less(a.controller, b.controller);
    return a.cell < b.cell;
  });
  StudyDirectory out(out_dir, effective, info, "merge --out");
  // a directory of this study's rows may be merged into again; any other rows are never replaced
  if (!out.rows().empty()) {
    std::vector<std::string> had, merged;
    for (const auto& r : out.rows()) had.push_back(format_trial_row(r));
    for (const auto& r : rows) merged.push_back(format_trial_row(r));
    std::sort(had.begin(), had.end());
    std::sort(merged.begin(), merged.end());
    if (had != merged) {
      throw ConfigError("merge --out " + out_dir +
                        ": holds trials of its own that the merge would replace; fix: give a " +
                        "new directory to --out");
    }
  }
  out.claim();
  const fs::path csv = fs::path(out_dir) / "trials.csv";
  if (fs::exists(csv)) fs::remove(csv);
  {
    TrialCsvWriter writer(out_dir);
    for (const auto& r : rows) writer.append(r);
  }
  write_study_outputs(summary, s, out_dir);
  return summary;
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
