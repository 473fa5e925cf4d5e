#include "results/study_verdict.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace rg {

namespace {

using Json = nlohmann::ordered_json;  // the reference's controller order

std::string cells_text(int cells, double cell_area) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%d cells (%.0f mm^2)", cells,
                static_cast<double>(cells) * cell_area);
  return buf;
}

// The reference's number at `path` (e.g. {"grid", "step_mm"}); ConfigError naming it when absent.
const Json& field(const Json& j, std::initializer_list<const char*> path, const std::string& ref) {
  const Json* at = &j;
  std::string name;
  for (const char* key : path) {
    name += name.empty() ? key : std::string(".") + key;
    if (!at->is_object() || !at->contains(key)) {
      throw ConfigError("--expect " + ref + ": no '" + name +
                        "' (not a grid study's summary.json); fix: give the summary.json a "
                        "`grid` study wrote");
    }
    at = &(*at)[key];
  }
  return *at;
}

int as_int(const Json& v, const std::string& what, const std::string& ref) {
  if (!v.is_number_integer()) {
    throw ConfigError("--expect " + ref + ": '" + what +
                      "' is not an integer; fix: give the summary.json a `grid` study wrote");
  }
  return v.get<int>();
}

// The increase in percent of n over d successes (the same cell area on both).
double increase_pct(int n, int d) { return (static_cast<double>(n) / d - 1.0) * 100.0; }

void check_same_grid(const StudyInfo& info, const Json& ref, const std::string& name) {
  const Json& step = field(ref, {"grid", "step_mm"}, name);
  if (!step.is_number() || std::abs(step.get<double>() - info.step_mm) > 1e-9) {
    throw ConfigError("--expect " + name + ": a " + step.dump() + " mm grid, this study's is " +
                      short_number(info.step_mm) +
                      " mm; fix: a reference written by a study of the same grid");
  }
  const Json& ix = field(ref, {"grid", "ix"}, name);
  const Json& iy = field(ref, {"grid", "iy"}, name);
  const Json want_ix = {info.ix_min, info.ix_max}, want_iy = {info.iy_min, info.iy_max};
  if (ix != want_ix || iy != want_iy) {
    throw ConfigError("--expect " + name + ": cells ix " + ix.dump() + ", iy " + iy.dump() +
                      ", this study's ix " + want_ix.dump() + ", iy " + want_iy.dump() +
                      "; fix: a reference written by a study of the same grid");
  }
}

Json parse_reference(const std::string& reference_text, const std::string& reference) {
  try {
    return Json::parse(reference_text);
  } catch (const Json::exception& e) {
    throw ConfigError("--expect " + reference + ": not JSON (" + printable(e.what(), 120) +
                      "); fix: give the summary.json a `grid` study wrote");
  }
}

}  // namespace

bool StudyVerdict::ok() const { return failures() == 0; }

int StudyVerdict::failures() const {
  int n = 0;
  for (const VerdictCheck& c : checks) n += c.gates && !c.ok;
  return n;
}

void check_reference(const std::string& reference_text, const std::string& reference,
                     const StudyInfo& info) {
  check_same_grid(info, parse_reference(reference_text, reference), reference);
}

StudyVerdict judge_study(const StudySummary& s, const std::string& reference_text,
                         const std::string& reference, int tolerance_cells) {
  const Json ref = parse_reference(reference_text, reference);
  check_same_grid(s.info, ref, reference);
  StudyVerdict v;
  v.reference = reference;
  v.tolerance_cells = tolerance_cells;
  const Json& controllers = field(ref, {"controllers"}, reference);
  if (!controllers.is_object() || controllers.empty()) {
    throw ConfigError("--expect " + reference +
                      ": no controllers; fix: give the summary.json a `grid` study wrote");
  }
  const double cell = s.cell_area_mm2;
  std::vector<std::pair<std::string, int>> expected;  // (controller, reference successes)
  for (auto it = controllers.begin(); it != controllers.end(); ++it) {
    const std::string name = it.key();
    const int want = as_int(field(*it, {"successes"}, reference), name + ".successes", reference);
    expected.emplace_back(name, want);
    const ControllerSummary* got = s.find(name);
    VerdictCheck area{name + " area", true, true, ""};
    if (!got || got->trials == 0) {
      area.ok = false;
      area.text = name + ": not in this study, the reference has " + cells_text(want, cell);
      v.checks.push_back(area);
      continue;
    }
    const int moved = got->successes - want;
    area.ok = std::abs(moved) <= tolerance_cells;
    char buf[200];
    std::snprintf(buf, sizeof(buf), "%s: %s, reference %s +-%d: %+d cells", name.c_str(),
                  cells_text(got->successes, cell).c_str(), cells_text(want, cell).c_str(),
                  tolerance_cells, moved);
    area.text = buf;
    v.checks.push_back(area);
    const Json& bounded = field(*it, {"bounded"}, reference);
    if (bounded.is_boolean() && bounded.get<bool>() && !got->bounded) {
      v.checks.push_back({name + " bounded", false, true,
                          name + ": " + std::to_string(got->border_successes) +
                              " successes on the grid's border, the reference's set was bounded"});
    }
  }
  // the ratios the reference's areas give, and the range a move of the tolerance allows
  for (const AreaIncrease& inc : s.increases) {
    int n = -1, d = -1;
    for (const auto& [name, want] : expected) {
      if (name == inc.num) n = want;
      if (name == inc.den) d = want;
    }
    if (n < 0 || d <= tolerance_cells || !inc.valid) continue;
    const double lo = increase_pct(std::max(0, n - tolerance_cells), d + tolerance_cells);
    const double hi = increase_pct(n + tolerance_cells, d - tolerance_cells);
    char buf[200];
    std::snprintf(buf, sizeof(buf), "%s / %s: %+.1f %%, reference %+.1f %% (%+.1f ... %+.1f %%)",
                  inc.num.c_str(), inc.den.c_str(), inc.pct, increase_pct(n, d), lo, hi);
    v.checks.push_back(
        {inc.num + " / " + inc.den, inc.pct >= lo - 1e-9 && inc.pct <= hi + 1e-9, false, buf});
  }
  return v;
}

void print_verdict(std::FILE* out, const StudyVerdict& v) {
  for (const VerdictCheck& c : v.checks) {
    std::fprintf(out, "expect: %s: %s\n", c.text.c_str(),
                 c.ok ? "ok" : (c.gates ? "MOVED" : "moved (follows the areas)"));
  }
}

}  // namespace rg
