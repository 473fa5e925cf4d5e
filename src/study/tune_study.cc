#include "study/tune_study.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <sstream>

#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "results/line_figure.h"
#include "results/study_summary.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_schema.h"
#include "study/study_sweep.h"

namespace rg {
namespace {

std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

double value_of(const Scenario& s, const ScenarioKey& key) {
  YAML::Emitter e;
  key.emit(s, e);
  return std::stod(e.c_str());
}

std::string area_text(double mm2) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", mm2);
  return buf;
}

bool is_stiffness(const std::string& key) { return key.rfind("reflex.k_", 0) == 0; }

std::vector<TuneParam> make_params(const Scenario& s, const TuneOptions& o) {
  if (!(o.range_factor > 1.0 && o.range_factor <= 100.0)) {
    throw ConfigError("--range-factor " + g4(o.range_factor) +
                      ": expected above 1 and at most 100; fix: e.g. --range-factor 2");
  }
  const std::vector<std::string>& keys = o.params.empty() ? table_one_keys() : o.params;
  std::vector<TuneParam> out;
  for (const std::string& name : keys) {
    const ScenarioKey* key = find_scenario_key(name);
    if (key == nullptr || std::isnan(key->min)) {
      throw ConfigError("--params " + printable(name) +
                        ": not a number key of the scenario; fix: a key `reflexgrasp keys` lists "
                        "with a range, e.g. reflex.d_near");
    }
    // the controller's own parameters only: any other key (grid.step, task.*, object.*) changes
    // the yardstick, the trials the area is measured on, not the controller
    if (name.rfind("reflex.", 0) != 0 && name.rfind("grasp.", 0) != 0) {
      throw ConfigError("--params " + printable(name) +
                        ": not a parameter of the controller (reflex.*, grasp.*); tuning it would "
                        "change the trials the area is measured on; fix: name reflex.* or "
                        "grasp.* keys");
    }
    for (const TuneParam& p : out) {
      if (p.key == name) throw ConfigError("--params " + name + ": named twice; fix: name it once");
    }
    const double v = value_of(s, *key);
    if (!(v > 0)) {
      throw ConfigError("--params " + name + ": its value is " + g4(v) +
                        "; fix: tune only keys with a positive value (the search is in log scale)");
    }
    const double f = is_stiffness(name) ? 10.0 : o.range_factor;
    TuneParam p{name, v, std::max(key->min, v / f), std::min(key->max, v * f)};
    if (!(p.hi > p.lo)) {
      throw ConfigError("--params " + name + ": no room to search inside its range; fix: drop it");
    }
    out.push_back(p);
  }
  return out;
}

// normalized coordinate in [0, 1] <-> value, log scale, rounded to 4 significant digits
double to_value(const TuneParam& p, double x) {
  const double v =
      std::exp(std::log(p.lo) + std::clamp(x, 0.0, 1.0) * (std::log(p.hi) - std::log(p.lo)));
  return std::stod(g4(v));
}
double to_unit(const TuneParam& p, double v) {
  return std::clamp((std::log(v) - std::log(p.lo)) / (std::log(p.hi) - std::log(p.lo)), 0.0, 1.0);
}

Scenario with_values(const Scenario& s, const std::vector<TuneParam>& params,
                     const std::vector<double>& values) {
  std::vector<std::string> sets;
  for (std::size_t i = 0; i < params.size(); ++i)
    sets.push_back(params[i].key + "=" + g4(values[i]));
  return with_overrides(s, sets, "tune");
}

void write_tune_csv(const TuneReport& r, const std::filesystem::path& dir) {
  std::ostringstream csv;
  csv << "eval,variant,area_mm2,successes";
  for (const auto& p : r.params) csv << "," << p.key;
  csv << "\n";
  for (std::size_t i = 0; i < r.evals.size(); ++i) {
    const TuneEval& e = r.evals[i];
    csv << i << "," << e.variant << "," << area_text(e.area_mm2) << "," << e.successes;
    for (double v : e.values) csv << "," << g4(v);
    csv << "\n";
  }
  write_file_atomically((dir / "tune.csv").string(), csv.str());
}

void write_tune_json(const TuneReport& r, const Scenario& s, const TuneOptions& o,
                     const std::filesystem::path& dir) {
  nlohmann::ordered_json j;
  j["scenario"] = o.grid.scenario_name;
  j["controller"] = o.controller;
  j["algorithm"] = o.algorithm;
  j["budget_trials"] = o.budget;
  j["trials_per_eval"] = r.trials_per_eval;
  j["evals"] = r.evals.size();
  j["stop_reason"] = r.stop_reason;
  j["tuning_step_mm"] = s.grid.step * 1e3;
  j["start_area_mm2"] = r.evals.front().area_mm2;
  j["best_eval"] = r.best;
  j["best_area_mm2"] = r.evals[r.best].area_mm2;
  nlohmann::ordered_json ps = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const TuneParam& p = r.params[i];
    ps.push_back({{"key", p.key},
                  {"start", p.start},
                  {"lo", std::stod(g4(p.lo))},
                  {"hi", std::stod(g4(p.hi))},
                  {"best", r.evals[r.best].values[i]}});
  }
  j["params"] = ps;
  write_file_atomically((dir / "tune.json").string(), j.dump(2) + "\n");
}

void write_tune_figure(const TuneReport& r, const Scenario& s, const TuneOptions& o,
                       const std::filesystem::path& dir) {
  LineFigure fig;
  fig.title =
      "Tuning " + o.controller + " (" + o.algorithm + ", " + g4(s.grid.step * 1e3) + " mm grid)";
  fig.y_label = "success area [mm\u00b2]";
  fig.width_px = 900;
  LinePanel panel;
  panel.title = "area per evaluation";
  panel.x_label = "evaluation";
  LineSeries each{"evaluated", controller_line_colour("partial"), {}};
  LineSeries best_so_far{"best so far", controller_line_colour(o.controller), {}};
  double top = -1;
  for (std::size_t i = 0; i < r.evals.size(); ++i) {
    each.points.push_back({static_cast<double>(i), r.evals[i].area_mm2});
    top = std::max(top, r.evals[i].area_mm2);
    best_so_far.points.push_back({static_cast<double>(i), top});
  }
  const int n = static_cast<int>(r.evals.size());
  for (int t = 0; t < n; t += std::max(1, n / 8)) panel.x_ticks.push_back(t);
  panel.series = {each, best_so_far};
  fig.panels = {panel};
  write_line_figure(fig, dir.string(), "tune");
}

void write_outputs(const TuneReport& r, const Scenario& s, const TuneOptions& o,
                   const std::string& header) {
  const std::filesystem::path dir(o.grid.out_dir);
  write_tune_csv(r, dir);
  write_tune_json(r, s, o, dir);
  // the best as a scenario `grid` runs: the input scenario, its own grid step, tuned values
  Scenario best = with_values(s, r.params, r.evals[r.best].values);
  best.grid.step = o.output_step;
  best.controller.kind = o.controller;
  write_file_atomically((dir / "tuned.yaml").string(), header + scenario_to_yaml(best));
  write_tune_figure(r, s, o, dir);
}

}  // namespace

const std::vector<std::string>& table_one_keys() {
  static const std::vector<std::string> keys = {
      "reflex.d_out_thresh", "reflex.d_fwd_thresh", "reflex.d_in_thresh", "reflex.d_in_des",
      "reflex.k_out",        "reflex.k_fwd",        "reflex.k_in",        "reflex.d_near",
      "reflex.d_far",        "reflex.d_occlude",    "reflex.gamma_a_deg", "reflex.r_power",
      "reflex.gamma_v",      "reflex.gamma_f",      "reflex.t_fail"};
  return keys;
}

namespace {

nlopt::algorithm tune_algorithm(const TuneOptions& o, int params) {
  if (o.algorithm == "bobyqa") {
    if (params < 2) {
      throw ConfigError(
          "--params: BOBYQA needs at least 2 parameters; fix: name another or use "
          "--algorithm crs2");
    }
    return nlopt::LN_BOBYQA;
  }
  if (o.algorithm == "crs2") return nlopt::GN_CRS2_LM;
  throw ConfigError("--algorithm " + printable(o.algorithm) + ": unknown; fix: bobyqa or crs2");
}

// how many grid studies the trial budget pays for (each is one trial per cell)
int evaluations_in_budget(const TuneOptions& o, int cells) {
  const int max_evals = o.budget / std::max(1, cells);
  if (max_evals < 1) {
    throw ConfigError("--budget " + std::to_string(o.budget) + ": one evaluation is " +
                      std::to_string(cells) + " trials (the grid's cells); fix: --budget " +
                      std::to_string(cells) + " or more");
  }
  return max_evals;
}

// One evaluation is one grid study of the controller with the parameters' values; a repeated
// point (to 4 digits) is answered from the cache, and the budget ends the search.
class TuneEvaluator {
 public:
  TuneEvaluator(const Scenario& s, const TuneOptions& o, const std::vector<TuneParam>& params,
                int max_evals, TuneReport& report)
      : s_(s), params_(params), max_evals_(max_evals), report_(report), grid_(o.grid) {
    grid_.controllers = {o.controller};
    grid_.out_dir = (std::filesystem::path(o.grid.out_dir) / "evals").string();
  }

  double operator()(const std::vector<double>& values) {
    std::string key;
    for (double v : values) key += g4(v) + ",";
    if (auto it = cache_.find(key); it != cache_.end()) return report_.evals[it->second].area_mm2;
    if (static_cast<int>(report_.evals.size()) >= max_evals_) throw nlopt::forced_stop();
    char name[32];
    std::snprintf(name, sizeof(name), "eval_%03zu", report_.evals.size());
    const GridStudyReport g = run_sweep_variant({name, with_values(s_, params_, values)}, grid_);
    const ControllerSummary& c = g.summary.controllers.front();
    report_.evals.push_back({name, values, c.area_mm2, c.successes});
    report_.trials_run += g.trials_run;
    report_.trials_resumed += g.trials_resumed;
    cache_[key] = report_.evals.size() - 1;
    // only a strictly larger area replaces the best: ties keep the earlier (Table I first)
    if (c.area_mm2 > report_.evals[report_.best].area_mm2) {
      report_.best = static_cast<int>(report_.evals.size()) - 1;
    }
    return c.area_mm2;
  }

 private:
  const Scenario& s_;
  const std::vector<TuneParam>& params_;
  const int max_evals_;
  TuneReport& report_;
  GridStudyOptions grid_;
  std::map<std::string, std::size_t> cache_;  // rounded values -> eval
};

// NLopt over the unit cube from `start`; the reason it stopped. An evaluation's own error
// (not NLopt's bare "nlopt failure") is rethrown.
std::string optimize(nlopt::algorithm algorithm, const std::vector<TuneParam>& params,
                     const std::vector<double>& start, int max_evals, std::uint64_t seed,
                     TuneEvaluator& evaluate) {
  const auto n = static_cast<unsigned>(params.size());
  nlopt::srand(seed);  // CRS2's random population, fixed by the scenario's seed
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(50 * max_evals + 100);  // the budget is counted by the evaluator; a safety net
  opt.set_xtol_abs(1e-3);
  if (algorithm == nlopt::LN_BOBYQA) opt.set_initial_step(0.25);
  struct Context {
    const std::vector<TuneParam>* params;
    TuneEvaluator* eval;
    std::exception_ptr failure;
  } context{&params, &evaluate, nullptr};
  opt.set_max_objective(
      [](unsigned dims, const double* x, double*, void* data) -> double {
        auto* c = static_cast<Context*>(data);
        std::vector<double> values;
        for (unsigned i = 0; i < dims; ++i) values.push_back(to_value((*c->params)[i], x[i]));
        try {
          return (*c->eval)(values);
        } catch (const nlopt::forced_stop&) {
          throw;
        } catch (...) {
          // NLopt would turn it into a bare "nlopt failure": keep it and stop
          c->failure = std::current_exception();
          throw nlopt::forced_stop();
        }
      },
      &context);
  std::vector<double> x;
  for (std::size_t i = 0; i < params.size(); ++i) x.push_back(to_unit(params[i], start[i]));
  double best_value = 0.0;
  std::string reason;
  try {
    reason = opt.optimize(x, best_value) == nlopt::MAXEVAL_REACHED ? "maxeval" : "converged";
  } catch (const nlopt::forced_stop&) {
    reason = "budget";
  } catch (const nlopt::roundoff_limited&) {
    reason = "roundoff_limited";
  }
  if (context.failure) std::rethrow_exception(context.failure);
  return reason;
}

std::string tune_header(const TuneReport& report, const Scenario& s, const TuneOptions& o) {
  return "# reflexgrasp tune: " + o.controller + " controller, " + o.algorithm + ", " +
         std::to_string(report.evals.size()) + " evaluations on the " + g4(s.grid.step * 1e3) +
         " mm grid of " + o.grid.scenario_name + "\n" + "# area " +
         area_text(report.evals[report.best].area_mm2) + " mm2 (start " +
         area_text(report.evals.front().area_mm2) + " mm2); every other key as given\n";
}

}  // namespace

// The stages of a tune: its parameters, algorithm and budget checked, the start (the scenario's
// own values) evaluated as the reference, the search, then the outputs.
TuneReport run_tune_study(const Scenario& s, const TuneOptions& o) {
  const std::vector<TuneParam> params = make_params(s, o);
  const nlopt::algorithm algorithm = tune_algorithm(o, static_cast<int>(params.size()));
  controller_kind(o.controller);  // an unknown name is refused here
  const int cells = static_cast<int>(GridCells(s.grid).size());
  const int max_evals = evaluations_in_budget(o, cells);
  check_sweep_dir(o.grid.out_dir, "--out", ResultsKind::kTune);
  std::vector<double> start;
  for (const TuneParam& p : params) start.push_back(std::stod(g4(p.start)));
  with_values(s, params, start);  // validated before the first trial

  TuneReport report;
  report.params = params;
  report.trials_per_eval = cells;
  const auto t0 = std::chrono::steady_clock::now();
  TuneEvaluator evaluate(s, o, params, max_evals, report);
  evaluate(start);  // the scenario's own values: the reference every result is compared to
  report.stop_reason = optimize(algorithm, params, start, max_evals, s.seed, evaluate);
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_outputs(report, s, o, tune_header(report, s, o));
  return report;
}

void print_tune_report(std::FILE* out, const TuneReport& r) {
  const TuneEval& best = r.evals[r.best];
  const TuneEval& start = r.evals.front();
  std::fprintf(out, "%zu evaluations of %d trials (stop: %s); best eval %d\n", r.evals.size(),
               r.trials_per_eval, r.stop_reason.c_str(), r.best);
  std::fprintf(out, "area: start %.1f mm2, best %.1f mm2 (%+.1f%%)\n", start.area_mm2,
               best.area_mm2,
               start.area_mm2 > 0 ? (best.area_mm2 / start.area_mm2 - 1) * 100 : 0.0);
  std::fprintf(out, "%-22s %10s %10s %10s %10s\n", "key", "start", "best", "lo", "hi");
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const TuneParam& p = r.params[i];
    std::fprintf(out, "%-22s %10.4g %10.4g %10.4g %10.4g\n", p.key.c_str(), p.start, best.values[i],
                 p.lo, p.hi);
  }
}

}  // namespace rg
