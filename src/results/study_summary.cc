#include "results/study_summary.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "control/controller_table.h"
#include "core/error.h"
#include "results/model_files_json.h"
#include "results/trial_csv.h"

namespace rg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PaperIncrease {
  const char* key;
  const char* num;
  const char* den;
  double pct;
};
// Sec. V-A: +29.2 %, +55.6 %, +20.4 %.
constexpr PaperIncrease kPaperIncreases[] = {
    {"partial_over_baseline", "partial", "baseline", 29.2},
    {"full_over_baseline", "full", "baseline", 55.6},
    {"full_over_partial", "full", "partial", 20.4},
};

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// fixed decimals keep summary.json short and stable; NaN becomes null.
nlohmann::ordered_json rounded(double v, int decimals) {
  if (!std::isfinite(v)) return nullptr;
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;
  return r;
}

// "mjWARN_BADQACC (bad qacc) at t=0.1 s" -> "mjWARN_BADQACC"; other texts up to " at t=".
std::string sim_fault_warning(const std::string& fault) {
  std::size_t end = fault.find(" (");
  if (end == std::string::npos) end = fault.find(" at t=");
  return fault.empty() ? "unknown" : fault.substr(0, end);
}

// The sums over one controller's rows that become its means and extremes.
struct RowTotals {
  double ttg_sum = 0.0, regrasp_sum = 0.0;
  int ttg_n = 0;
  std::vector<double> forces, grip_forces;  // of the trials whose physics holds
};

void count_sim_fault(const TrialRecord& r, ControllerSummary& s) {
  ++s.sim_faults;
  const std::string warning = sim_fault_warning(r.fault);
  auto it = std::find_if(s.sim_fault_warnings.begin(), s.sim_fault_warnings.end(),
                         [&](const auto& w) { return w.first == warning; });
  if (it == s.sim_fault_warnings.end()) {
    s.sim_fault_warnings.emplace_back(warning, 1);
  } else {
    ++it->second;
  }
}

void add_row(const TrialRecord& r, const StudyInfo& info, ControllerSummary& s, RowTotals& t) {
  ++s.trials;
  ++s.outcome_counts[static_cast<int>(r.outcome)];
  t.regrasp_sum += r.regrasps;
  s.command_violations += r.command_violations;
  s.aim_assumed += r.aim_assumed;
  s.aim_circle_limited += r.aim_circle_limited;
  bool clamped = false;
  for (int k = 0; k < hw::kClampKinds; ++k) {
    s.wire_clamps.n[k] += static_cast<std::uint64_t>(r.wire_clamps[k]);
    clamped = clamped || r.wire_clamps[k] > 0;
  }
  s.wire_clamp_trials += clamped;
  if (r.outcome != TrialOutcome::kSimFault) {
    t.forces.push_back(r.peak_force);
    t.grip_forces.push_back(r.peak_grip_force);
  } else {
    count_sim_fault(r, s);
  }
  s.tried_cells.emplace_back(r.ix, r.iy);
  if (r.outcome == TrialOutcome::kInsideHand) s.inside_hand_cells.emplace_back(r.ix, r.iy);
  if (!r.success) return;
  ++s.successes;
  s.set_down += r.set_down;
  if (r.set_down) s.set_down_cells.emplace_back(r.ix, r.iy);
  if (r.time_to_grasp >= 0.0) {
    t.ttg_sum += r.time_to_grasp;
    ++t.ttg_n;
  }
  s.success_cells.emplace_back(r.ix, r.iy);
  if (r.ix == info.ix_min || r.ix == info.ix_max || r.iy == info.iy_min || r.iy == info.iy_max) {
    ++s.border_successes;
  }
}

void finish_summary(const RowTotals& t, double cell_area, ControllerSummary& s) {
  std::sort(s.success_cells.begin(), s.success_cells.end());
  std::sort(s.tried_cells.begin(), s.tried_cells.end());
  std::sort(s.inside_hand_cells.begin(), s.inside_hand_cells.end());
  std::sort(s.set_down_cells.begin(), s.set_down_cells.end());
  s.area_mm2 = s.successes * cell_area;
  s.mean_time_to_grasp_s = t.ttg_n > 0 ? t.ttg_sum / t.ttg_n : kNaN;
  s.mean_regrasps = s.trials > 0 ? t.regrasp_sum / s.trials : kNaN;
  s.peak_force_max_n =
      t.forces.empty() ? kNaN : *std::max_element(t.forces.begin(), t.forces.end());
  s.peak_force_median_n = median(t.forces);
  s.peak_grip_force_max_n =
      t.grip_forces.empty() ? kNaN : *std::max_element(t.grip_forces.begin(), t.grip_forces.end());
  std::sort(s.sim_fault_warnings.begin(), s.sim_fault_warnings.end());
  s.complete = s.trials == s.cells_expected;
  s.bounded = s.border_successes == 0;
}

ControllerSummary summarize_controller(const std::string& name,
                                       const std::vector<TrialRecord>& rows, const StudyInfo& info,
                                       double cell_area) {
  ControllerSummary s;
  s.name = name;
  s.cells_expected = (info.ix_max - info.ix_min + 1) * (info.iy_max - info.iy_min + 1);
  RowTotals totals;
  for (const TrialRecord& row : rows) {
    if (row.controller == name) add_row(row, info, s, totals);
  }
  finish_summary(totals, cell_area, s);
  return s;
}

}  // namespace

bool controller_order_less(const std::string& a, const std::string& b) {
  const int ra = controller_rank(a), rb = controller_rank(b);
  return ra != rb ? ra < rb : a < b;
}

const ControllerSummary* StudySummary::find(const std::string& name) const {
  for (const ControllerSummary& c : controllers) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

double paper_area_mm2(const std::string& controller) {
  const ControllerSpec* c = find_controller(controller);
  return c ? c->paper_area_mm2 : 0.0;
}

StudySummary summarize_study(std::vector<TrialRecord> rows, const StudyInfo& info) {
  RG_CHECK(info.step_mm > 0.0, "StudyInfo.step_mm must be positive");
  RG_CHECK(info.ix_min <= info.ix_max && info.iy_min <= info.iy_max, "StudyInfo: empty grid");
  std::sort(rows.begin(), rows.end(), [](const TrialRecord& a, const TrialRecord& b) {
    if (a.controller != b.controller) return controller_order_less(a.controller, b.controller);
    return a.cell < b.cell;
  });
  const std::string fix = "; fix: trials.csv is from another study: use a fresh --out directory";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const TrialRecord& r = rows[i];
    if (i > 0 && rows[i - 1].controller == r.controller && rows[i - 1].cell == r.cell) {
      throw ConfigError("trials.csv: controller '" + r.controller + "' cell " +
                        std::to_string(r.cell) + " appears twice" + fix);
    }
    if (r.ix < info.ix_min || r.ix > info.ix_max || r.iy < info.iy_min || r.iy > info.iy_max) {
      throw ConfigError("trials.csv: controller '" + r.controller + "' cell " +
                        std::to_string(r.cell) + " at (" + std::to_string(r.ix) + ", " +
                        std::to_string(r.iy) + ") lies outside the grid" + fix);
    }
  }

  StudySummary out;
  out.info = info;
  out.cell_area_mm2 = info.step_mm * info.step_mm;
  std::vector<std::string> names = info.controllers;
  std::vector<std::string> extra;
  for (const TrialRecord& r : rows) {
    if (std::find(names.begin(), names.end(), r.controller) == names.end() &&
        std::find(extra.begin(), extra.end(), r.controller) == extra.end()) {
      extra.push_back(r.controller);
    }
  }
  names.insert(names.end(), extra.begin(), extra.end());  // rows are sorted canonically already
  out.info.controllers = names;

  for (const std::string& name : names) {
    out.controllers.push_back(summarize_controller(name, rows, info, out.cell_area_mm2));
  }

  compute_increases(out);
  return out;
}

StudySummary set_down_view(const StudySummary& s) {
  StudySummary out = s;
  for (ControllerSummary& c : out.controllers) {
    c.successes = c.set_down;
    c.success_cells = c.set_down_cells;
    c.area_mm2 = c.set_down * out.cell_area_mm2;
  }
  compute_increases(out);
  return out;
}

void compute_increases(StudySummary& out) {
  out.increases.clear();
  for (const PaperIncrease& p : kPaperIncreases) {
    AreaIncrease inc;
    inc.key = p.key;
    inc.num = p.num;
    inc.den = p.den;
    inc.paper_pct = p.pct;
    const ControllerSummary* num = out.find(p.num);
    const ControllerSummary* den = out.find(p.den);
    if (num != nullptr && den != nullptr && num->trials > 0 && den->trials > 0 &&
        den->area_mm2 > 0.0) {
      inc.valid = true;
      inc.pct = (num->area_mm2 / den->area_mm2 - 1.0) * 100.0;
    }
    out.increases.push_back(inc);
  }
}

nlohmann::ordered_json summary_to_json(const StudySummary& s) {
  using Json = nlohmann::ordered_json;
  const StudyInfo& info = s.info;
  Json j;
  j["scenario"] = info.scenario;
  j["seed"] = info.seed;
  Json& grid = j["grid"];
  grid["step_mm"] = info.step_mm;
  grid["cell_area_mm2"] = rounded(s.cell_area_mm2, 4);
  grid["ix"] = {info.ix_min, info.ix_max};
  grid["iy"] = {info.iy_min, info.iy_max};
  grid["dx_mm"] = {rounded(info.ix_min * info.step_mm, 3), rounded(info.ix_max * info.step_mm, 3)};
  grid["dy_mm"] = {rounded(info.iy_min * info.step_mm, 3), rounded(info.iy_max * info.step_mm, 3)};
  grid["cells"] = (info.ix_max - info.ix_min + 1) * (info.iy_max - info.iy_min + 1);
  grid["nominal_xy_m"] = {rounded(info.nominal_x_m, 6), rounded(info.nominal_y_m, 6)};

  Json& controllers = j["controllers"];
  controllers = Json::object();
  for (const ControllerSummary& c : s.controllers) {
    Json& e = controllers[c.name];
    e["area_mm2"] = rounded(c.area_mm2, 4);
    e["successes"] = c.successes;
    e["set_down"] = c.set_down;
    e["set_down_area_mm2"] = rounded(c.set_down * s.cell_area_mm2, 4);
    e["trials"] = c.trials;
    e["cells_expected"] = c.cells_expected;
    e["complete"] = c.complete;
    e["bounded"] = c.bounded;
    e["border_successes"] = c.border_successes;
    e["inside_hand_cells"] = c.inside_hand_cells.size();
    Json& outcomes = e["outcomes"];
    for (int i = 0; i < kNumOutcomes; ++i) {
      outcomes[to_string(static_cast<TrialOutcome>(i))] = c.outcome_counts[i];
    }
    e["mean_time_to_grasp_s"] = rounded(c.mean_time_to_grasp_s, 4);
    e["mean_regrasps"] = rounded(c.mean_regrasps, 4);
    e["peak_force_max_n"] = rounded(c.peak_force_max_n, 3);
    e["peak_force_median_n"] = rounded(c.peak_force_median_n, 3);
    e["peak_grip_force_max_n"] = rounded(c.peak_grip_force_max_n, 3);
    e["command_violations"] = c.command_violations;
    e["aim_assumed"] = c.aim_assumed;
    e["aim_circle_limited"] = c.aim_circle_limited;
    Json& clamps = e["wire_clamps"];
    for (int k = 0; k < hw::kClampKinds; ++k) {
      clamps[hw::clamp_kind_name(static_cast<hw::ClampKind>(k))] = c.wire_clamps.n[k];
    }
    e["wire_clamp_trials"] = c.wire_clamp_trials;
    e["sim_faults"] = c.sim_faults;
    Json& warnings = e["sim_fault_warnings"];
    warnings = Json::object();
    for (const auto& [name, n] : c.sim_fault_warnings) warnings[name] = n;
    const double paper = paper_area_mm2(c.name);
    e["paper_area_mm2"] = paper > 0.0 ? Json(paper) : Json(nullptr);
    e["area_vs_paper_pct"] =
        paper > 0.0 && c.trials > 0 ? rounded((c.area_mm2 / paper - 1.0) * 100.0, 2) : nullptr;
  }

  Json& inc = j["increase_pct"];
  Json& paper_inc = j["paper"]["increase_pct"];
  for (const AreaIncrease& a : s.increases) {
    inc[a.key] = a.valid ? rounded(a.pct, 2) : Json(nullptr);
    paper_inc[a.key] = a.paper_pct;
  }
  Json& paper_area = j["paper"]["area_mm2"];
  for (const ControllerSpec& c : kPaperControllers) paper_area[c.name] = c.paper_area_mm2;
  j["model_files"] = model_files_to_json(info.model_files);
  return j;
}

void write_summary_json(const StudySummary& summary, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = (std::filesystem::path(dir) / "summary.json").string();
  write_file_atomically(path, summary_to_json(summary).dump(2) + "\n");
}

void print_summary_table(std::FILE* out, const StudySummary& s) {
  std::fprintf(out, "grid study: %s, %.2f mm grid (%g mm^2 per cell), %d x %d cells\n",
               s.info.scenario.c_str(), s.info.step_mm, s.cell_area_mm2,
               s.info.ix_max - s.info.ix_min + 1, s.info.iy_max - s.info.iy_min + 1);
  std::fprintf(out, "%-10s %7s %7s %9s %12s %12s %9s %8s  %s\n", "controller", "trials", "inside",
               "successes", "area [mm^2]", "paper [mm^2]", "vs paper", "bounded", "failures");
  for (const ControllerSummary& c : s.controllers) {
    const double paper = paper_area_mm2(c.name);
    char paper_col[32] = "-", vs_col[32] = "-";
    if (paper > 0.0) {
      std::snprintf(paper_col, sizeof(paper_col), "%.0f", paper);
      if (c.trials > 0) {
        std::snprintf(vs_col, sizeof(vs_col), "%+.1f%%", (c.area_mm2 / paper - 1.0) * 100.0);
      }
    }
    std::string failures;
    for (int i = 1; i < kNumOutcomes; ++i) {
      if (c.outcome_counts[i] == 0 || i == static_cast<int>(TrialOutcome::kInsideHand)) continue;
      if (!failures.empty()) failures += ", ";
      failures += std::string(to_string(static_cast<TrialOutcome>(i))) + " " +
                  std::to_string(c.outcome_counts[i]);
    }
    const int inside = static_cast<int>(c.inside_hand_cells.size());
    std::fprintf(out, "%-10s %7d %7d %9d %12.2f %12s %9s %8s  %s\n", c.name.c_str(),
                 c.trials - inside, inside, c.successes, c.area_mm2, paper_col, vs_col,
                 c.bounded ? (c.complete ? "yes" : "yes*") : "NO", failures.c_str());
  }
  std::fprintf(out, "%-24s %9s %9s\n", "increase", "ours", "paper");
  for (const AreaIncrease& a : s.increases) {
    char ours[32] = "-";
    if (a.valid) std::snprintf(ours, sizeof(ours), "%+.1f%%", a.pct);
    const std::string label = a.num + " / " + a.den;
    std::fprintf(out, "%-24s %9s %+8.1f%%\n", label.c_str(), ours, a.paper_pct);
  }
  for (const ControllerSummary& c : s.controllers) {
    if (!c.bounded) {
      std::fprintf(out, "note: %s has %d successes on the grid border: widen the grid\n",
                   c.name.c_str(), c.border_successes);
    }
    if (c.successes > 0) {
      std::fprintf(out,
                   "note: %s set %d of its %d successes down standing at the place (%.0f mm^2)\n",
                   c.name.c_str(), c.set_down, c.successes, c.set_down * s.cell_area_mm2);
    }
    if (!c.inside_hand_cells.empty()) {
      std::fprintf(out,
                   "note: %s: %zu cells start with the object inside the open hand or in its way "
                   "in: not trials, in no area (outcome inside_hand, hatched)\n",
                   c.name.c_str(), c.inside_hand_cells.size());
    }
    if (!c.complete) {
      std::fprintf(out, "note: %s ran %d of %d cells (* bounded only among the cells run)\n",
                   c.name.c_str(), c.trials, c.cells_expected);
    }
    if (c.sim_faults > 0) {
      std::string names;
      for (const auto& [name, n] : c.sim_fault_warnings) {
        names += (names.empty() ? "" : ", ") + name + " " + std::to_string(n);
      }
      std::fprintf(out,
                   "note: %s had %d simulation faults (%s): their physics is not trustworthy "
                   "(trials.csv fault column)\n",
                   c.name.c_str(), c.sim_faults, names.c_str());
    }
    if (c.aim_assumed > 0) {
      std::fprintf(out,
                   "note: %s aimed %d closes at an object its inward rays had not seen (assumed on "
                   "the palm's axis; trials.csv aim_assumed)\n",
                   c.name.c_str(), c.aim_assumed);
    }
    if (c.aim_circle_limited > 0) {
      std::fprintf(out,
                   "note: %s aimed %d closes at a seen circle it had to limit (radius clamped to "
                   "1-8 cm, or beside the palm ray; trials.csv aim_circle_limited)\n",
                   c.name.c_str(), c.aim_circle_limited);
    }
    if (c.command_violations > 0) {
      std::fprintf(out,
                   "note: %s sent %d commands outside joint or torque limits (trials.csv "
                   "command_violations)\n",
                   c.name.c_str(), c.command_violations);
    }
    if (c.wire_clamps.total() > 0) {
      std::fprintf(out,
                   "note: %s: the wire clamped %llu command fields in %d trials (%s; trials.csv "
                   "wire_clamps_*)\n",
                   c.name.c_str(), static_cast<unsigned long long>(c.wire_clamps.total()),
                   c.wire_clamp_trials, hw::clamp_counts_text(c.wire_clamps).c_str());
    }
  }
}

}  // namespace rg
