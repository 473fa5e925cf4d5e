#include "study/probability_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "core/error.h"
#include "results/figure_text.h"
#include "scenario/scenario_loader.h"
#include "study/probability_figure.h"
#include "study/study_sweep.h"

namespace rg {
namespace {

// 4 decimals: the friction a repeat draws is written to its scenario.yaml and read back exactly
double round4(double v) { return std::round(v * 1e4) / 1e4; }

void check_range(const std::array<double, 2>& r, const char* flag) {
  if (!(r[0] > 0 && r[0] <= r[1] && r[1] <= 2)) {
    throw ConfigError(std::string(flag) + " " + format_number("%g", r[0]) + ":" +
                      format_number("%g", r[1]) +
                      ": expected LO:HI with 0 < LO <= HI <= 2; fix: e.g. " + flag + " 0.6:1.0");
  }
}

Scenario repeat_scenario(const Scenario& s, const ProbabilityOptions& o, int r) {
  Scenario out = s;
  out.seed = s.seed + static_cast<std::uint64_t>(r);
  // the repeat's frictions: one draw per repeat (the same cup and table all day), seeded
  std::mt19937_64 rng(out.seed * 0x9E3779B97F4A7C15ull + 0x70726f62ull);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto& f = o.finger_friction;
  const auto& t = o.surface_friction;
  out.object.friction = round4(f[0] + (f[1] - f[0]) * u(rng));
  out.scene.surface_friction = round4(t[0] + (t[1] - t[0]) * u(rng));
  out.sensors.tof_noise_std = o.tof_noise_std;
  out.sensors.force_noise_std = o.force_noise_std;
  out.variation.placement = o.placement;
  out.variation.yaw_deg = o.yaw_deg;
  check_loadable(out, "prob repeat " + std::to_string(r));  // through the key registry
  return out;
}

std::string cells_csv(const ProbabilityReport& r) {
  std::ostringstream csv;
  csv << "controller,cell,ix,iy,dx_mm,dy_mm,trials,successes,p,wilson_lo,wilson_hi\n";
  for (const auto& c : r.controllers) {
    for (const auto& cell : c.cells) {
      csv << c.name << "," << cell.cell << "," << cell.ix << "," << cell.iy << ","
          << format_number("%.2f", cell.ix * r.info.step_mm) << ","
          << format_number("%.2f", cell.iy * r.info.step_mm) << "," << cell.trials << ","
          << cell.successes << "," << format_number("%.6f", cell.p) << ","
          << format_number("%.6f", cell.wilson.lo) << "," << format_number("%.6f", cell.wilson.hi)
          << "\n";
    }
  }
  return csv.str();
}

}  // namespace

ProbabilityReport summarize_probability(const std::vector<StudySummary>& repeats) {
  RG_CHECK(!repeats.empty(), "summarize_probability: no repeat");
  ProbabilityReport out;
  out.info = repeats[0].info;
  out.cell_area_mm2 = repeats[0].cell_area_mm2;
  out.repeats = static_cast<int>(repeats.size());
  const StudyInfo& info = out.info;
  const int nx = info.ix_max - info.ix_min + 1;
  for (const ControllerSummary& first : repeats[0].controllers) {
    ControllerProbability cp;
    cp.name = first.name;
    std::map<GridCell, CellProbability> cells;
    for (int iy = info.iy_min; iy <= info.iy_max; ++iy) {
      for (int ix = info.ix_min; ix <= info.ix_max; ++ix) {
        cells[{ix, iy}] = {(iy - info.iy_min) * nx + (ix - info.ix_min), ix, iy, 0, 0, 0.0, {}};
      }
    }
    for (const StudySummary& rep : repeats) {
      const ControllerSummary* c = rep.find(first.name);
      RG_CHECK(c != nullptr, "summarize_probability: a repeat lacks a controller");
      for (const GridCell& g : c->tried_cells) ++cells[g].trials;
      for (const GridCell& g : c->success_cells) ++cells[g].successes;
      cp.repeat_areas_mm2.push_back(c->area_mm2);
    }
    double sum_p = 0.0, sum_lo = 0.0, sum_hi = 0.0;
    std::vector<CellProbability> ordered;
    for (auto& [key, cell] : cells) {
      (void)key;
      cell.p = cell.trials > 0 ? static_cast<double>(cell.successes) / cell.trials : 0.0;
      cell.wilson = wilson_interval(cell.successes, cell.trials);
      sum_p += cell.p;
      sum_lo += cell.wilson.lo;
      sum_hi += cell.wilson.hi;
      ordered.push_back(cell);
    }
    std::sort(ordered.begin(), ordered.end(),
              [](const CellProbability& a, const CellProbability& b) { return a.cell < b.cell; });
    cp.cells = ordered;
    cp.expected_area_mm2 = sum_p * out.cell_area_mm2;
    // an area lies in [0, the grid's]: the t interval is cut to that
    cp.area_ci_mm2 = mean_interval(cp.repeat_areas_mm2);
    const double grid_area = static_cast<double>(cells.size()) * out.cell_area_mm2;
    cp.area_ci_mm2 = {std::max(0.0, cp.area_ci_mm2.lo), std::min(grid_area, cp.area_ci_mm2.hi)};
    cp.wilson_sum_mm2 = {sum_lo * out.cell_area_mm2, sum_hi * out.cell_area_mm2};
    out.controllers.push_back(cp);
  }
  for (const AreaIncrease& first : repeats[0].increases) {
    IncreaseProbability ip;
    ip.key = first.key;
    ip.num = first.num;
    ip.den = first.den;
    ip.paper_pct = first.paper_pct;
    for (const StudySummary& rep : repeats) {
      for (const AreaIncrease& a : rep.increases) {
        if (a.key == first.key && a.valid) ip.repeat_pct.push_back(a.pct);
      }
    }
    if (ip.repeat_pct.empty()) continue;  // a controller of the pair did not run
    ip.mean_pct = mean_of(ip.repeat_pct);
    ip.ci_pct = mean_interval(ip.repeat_pct);
    ip.paper_inside = ip.paper_pct >= ip.ci_pct.lo && ip.paper_pct <= ip.ci_pct.hi;
    out.increases.push_back(ip);
  }
  return out;
}

nlohmann::ordered_json probability_to_json(const ProbabilityReport& r,
                                           const ProbabilityOptions& o) {
  using Json = nlohmann::ordered_json;
  auto round2 = [](double v) { return std::round(v * 100.0) / 100.0; };
  Json j;
  j["scenario"] = r.info.scenario;
  j["seed"] = r.info.seed;
  j["repeats"] = r.repeats;
  j["step_mm"] = r.info.step_mm;
  j["cell_area_mm2"] = r.cell_area_mm2;
  j["variation"] = {
      {"tof_noise_std_m", o.tof_noise_std},   {"force_noise_std_n", o.force_noise_std},
      {"placement_m", o.placement},           {"yaw_deg", o.yaw_deg},
      {"finger_friction", o.finger_friction}, {"surface_friction", o.surface_friction}};
  j["interval"] = "95 %: cells Wilson; expected area Student t over the repeats' areas";
  Json cs = Json::object();
  for (const auto& c : r.controllers) {
    int trials = 0, successes = 0;
    for (const auto& cell : c.cells) trials += cell.trials, successes += cell.successes;
    Json e;
    e["cells"] = c.cells.size();
    e["trials"] = trials;
    e["successes"] = successes;
    e["expected_area_mm2"] = round2(c.expected_area_mm2);
    e["area_ci95_mm2"] = {round2(c.area_ci_mm2.lo), round2(c.area_ci_mm2.hi)};
    e["wilson_sum_mm2"] = {round2(c.wilson_sum_mm2.lo), round2(c.wilson_sum_mm2.hi)};
    Json areas = Json::array();
    for (double a : c.repeat_areas_mm2) areas.push_back(round2(a));
    e["repeat_areas_mm2"] = areas;
    const double paper = paper_area_mm2(c.name);
    e["paper_area_mm2"] = paper > 0 ? Json(paper) : Json(nullptr);
    e["paper_inside_ci"] =
        paper > 0 ? Json(paper >= c.area_ci_mm2.lo && paper <= c.area_ci_mm2.hi) : Json(nullptr);
    cs[c.name] = e;
  }
  j["controllers"] = cs;
  Json inc = Json::object();
  for (const auto& a : r.increases) {
    inc[a.key] = {{"repeats", a.repeat_pct.size()},
                  {"mean_pct", round2(a.mean_pct)},
                  {"ci95_pct", {round2(a.ci_pct.lo), round2(a.ci_pct.hi)}},
                  {"paper_pct", a.paper_pct},
                  {"paper_inside_ci", a.paper_inside}};
  }
  j["increases"] = inc;
  return j;
}

ProbabilityReport run_probability_study(const Scenario& s, const ProbabilityOptions& o) {
  if (o.repeats < 1 || o.repeats > 1000) {
    throw ConfigError("--repeats " + std::to_string(o.repeats) +
                      ": expected 1..1000; fix: e.g. --repeats 10");
  }
  check_range(o.finger_friction, "--friction");
  check_range(o.surface_friction, "--surface-friction");
  check_sweep_dir(o.grid.out_dir, "--out", ResultsKind::kProbability);
  std::vector<SweepVariant> variants;
  for (int r = 0; r < o.repeats; ++r) {
    variants.push_back({"repeat_" + format_number("%02.0f", r), repeat_scenario(s, o, r)});
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<StudySummary> summaries;
  int run = 0, resumed = 0;
  for (const SweepVariant& v : variants) {
    const GridStudyReport g = run_sweep_variant(v, o.grid);
    summaries.push_back(g.summary);
    run += g.trials_run;
    resumed += g.trials_resumed;
  }
  ProbabilityReport report = summarize_probability(summaries);
  report.info.scenario = o.grid.scenario_name;
  report.trials_run = run;
  report.trials_resumed = resumed;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::filesystem::path dir(o.grid.out_dir);
  write_file_atomically((dir / "prob_cells.csv").string(), cells_csv(report));
  write_file_atomically((dir / "prob_summary.json").string(),
                        probability_to_json(report, o).dump(2) + "\n");
  write_probability_figure(report, s, o.grid.out_dir);
  return report;
}

void print_probability_table(std::FILE* out, const ProbabilityReport& r) {
  std::fprintf(out, "%d repeats, %.1f mm grid (95 %% intervals)\n", r.repeats, r.info.step_mm);
  std::fprintf(out, "%-10s %14s %22s %22s %12s\n", "controller", "E[area] mm2", "t interval",
               "sum of Wilson", "paper mm2");
  for (const auto& c : r.controllers) {
    const double paper = paper_area_mm2(c.name);
    std::fprintf(out, "%-10s %14.1f %10.1f..%-10.1f %10.1f..%-10.1f %12s\n", c.name.c_str(),
                 c.expected_area_mm2, c.area_ci_mm2.lo, c.area_ci_mm2.hi, c.wilson_sum_mm2.lo,
                 c.wilson_sum_mm2.hi, paper > 0 ? format_number("%.0f", paper).c_str() : "-");
  }
  for (const auto& a : r.increases) {
    std::fprintf(out, "%-24s %+8.1f%% [%+.1f, %+.1f]  paper %+.1f%% %s\n", a.key.c_str(),
                 a.mean_pct, a.ci_pct.lo, a.ci_pct.hi, a.paper_pct,
                 a.paper_inside ? "(inside)" : "(outside)");
  }
}

}  // namespace rg
