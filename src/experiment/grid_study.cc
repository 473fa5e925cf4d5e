#include "experiment/grid_study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "experiment/controller_factory.h"
#include "experiment/grasp_trial.h"
#include "experiment/grid_figure.h"
#include "experiment/output_path.h"
#include "experiment/peak_memory.h"
#include "experiment/progress_bar.h"
#include "experiment/study_directory.h"
#include "experiment/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"

namespace rg {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// whole cells inside [lo, hi] (an offset of 0, the nominal location, is always a cell)
int first_cell(double lo, double step) { return static_cast<int>(std::ceil(lo / step - 1e-9)); }
int last_cell(double hi, double step) { return static_cast<int>(std::floor(hi / step + 1e-9)); }

// README "Bad input": a study above this many trials needs --allow-large. Counted in doubles
// so an absurd grid.step cannot overflow the cell indices before it is refused.
constexpr double kMaxTrials = 100000;

void check_study_size(const GridConfig& g, std::size_t controllers, bool allow_large) {
  const double nx =
      std::floor(g.x_range[1] / g.step + 1e-9) - std::ceil(g.x_range[0] / g.step - 1e-9) + 1;
  const double ny =
      std::floor(g.y_range[1] / g.step + 1e-9) - std::ceil(g.y_range[0] / g.step - 1e-9) + 1;
  const double trials = std::max(0.0, nx) * std::max(0.0, ny) * static_cast<double>(controllers);
  if (trials > kMaxTrials && !allow_large) {
    char n[32];
    std::snprintf(n, sizeof(n), "%.0f", trials);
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

void write_study_outputs(const StudySummary& summary, const Scenario& s, const std::string& dir) {
  write_summary_json(summary, dir);
  GridFigureOptions figure;
  const double depth_mm = s.task.grasp_depth * 1e3;
  const double base_mm = PlatformGeometry{}.finger.base_half_spacing * 1e3;
  figure.finger_bases_mm = {{-depth_mm, base_mm}, {-depth_mm, -base_mm}};
  write_grid_figure(summary, figure, dir);
}

struct Task {
  ControllerKind kind;
  std::string controller;
  GridCellSpec cell;
};

}  // namespace

std::vector<GridCellSpec> grid_cells(const GridConfig& g) {
  std::vector<GridCellSpec> cells;
  for (int iy = first_cell(g.y_range[0], g.step); iy <= last_cell(g.y_range[1], g.step); ++iy) {
    for (int ix = first_cell(g.x_range[0], g.step); ix <= last_cell(g.x_range[1], g.step); ++ix) {
      cells.push_back({static_cast<int>(cells.size()), ix, iy, ix * g.step, iy * g.step});
    }
  }
  return cells;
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
      o.controllers.empty() ? split_list(s.grid.controllers) : o.controllers;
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
  const std::vector<GridCellSpec> cells = grid_cells(s.grid);
  const StudyInfo info = grid_study_info(s, o.scenario_name, ordered);

  // validate then claim: nothing is written until the first trial is
  StudyDirectory study(o.out_dir, scenario_to_yaml(s), info);
  const std::string csv = (std::filesystem::path(o.out_dir) / "trials.csv").string();
  std::set<std::pair<std::string, int>> finished;
  for (const TrialRecord& r : study.rows()) finished.insert({r.controller, r.cell});

  std::vector<Task> tasks;
  std::size_t index = 0;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    for (const GridCellSpec& c : cells) {
      const bool mine = static_cast<int>(index++ % o.shard_count) == o.shard_index;
      if (mine && !finished.count({ordered[k], c.cell})) tasks.push_back({kinds[k], ordered[k], c});
    }
  }

  GridStudyReport report;
  report.trials_resumed = static_cast<int>(finished.size());
  const ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  std::unique_ptr<TrialCsvWriter> writer;  // opened with the claim, at the first row
  ProgressBar progress(tasks.size() + finished.size(), o.progress_label, finished.size(), stderr,
                       o.progress ? ProgressBar::Mode::kAuto : ProgressBar::Mode::kSilent);

  // workers take tasks in order; finished rows wait in `pending` until every earlier task is
  // written, so trials.csv has the same order for any number of jobs
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::map<std::size_t, TrialRecord> pending;
  std::size_t next_to_write = 0;
  double simulated = 0.0;
  std::exception_ptr failure;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      const Task& t = tasks[i];
      TrialResult result;
      try {
        result =
            runner.run(t.kind, {t.cell.dx, t.cell.dy}, trial_seed(s.seed, t.kind, t.cell.cell));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = tasks.size();
        return;
      }
      result.record.cell = t.cell.cell;
      result.record.ix = t.cell.ix;
      result.record.iy = t.cell.iy;
      std::lock_guard<std::mutex> lock(mutex);
      simulated += result.simulated;
      pending.emplace(i, result.record);
      while (!pending.empty() && pending.begin()->first == next_to_write) {
        if (!writer) {
          study.claim();
          writer = std::make_unique<TrialCsvWriter>(o.out_dir);
        }
        writer->append(pending.begin()->second);
        pending.erase(pending.begin());
        ++next_to_write;
      }
      progress.advance(1, t.controller);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
  for (auto& th : threads) th.join();
  progress.finish();
  if (failure) std::rethrow_exception(failure);
  study.claim();  // no trial left to run: the outputs still belong to this study

  report.trials_run = static_cast<int>(tasks.size());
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
  const std::string effective = slurp_file((fs::path(shard_dirs[0]) / "scenario.yaml").string());
  std::vector<TrialRecord> rows;
  std::string scenario_name;
  std::vector<std::string> controllers;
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
    // every shard's summary names all the study's controllers, even those it ran no trial of
    for (const auto& [name, value] : json["controllers"].items()) {
      (void)value;
      if (std::find(controllers.begin(), controllers.end(), name) == controllers.end()) {
        controllers.push_back(name);
      }
    }
    for (TrialRecord& r : read_trials_csv((fs::path(dir) / "trials.csv").string())) {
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
  const StudyInfo info = grid_study_info(s, scenario_name, controllers);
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
