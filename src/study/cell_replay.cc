#include "study/cell_replay.h"

#include <charconv>
#include <filesystem>

#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

bool parse_int(std::string_view s, int& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && res.ec == std::errc() && res.ptr == s.data() + s.size();
}

}  // namespace

std::pair<int, int> parse_cell(const std::string& text) {
  const std::size_t comma = text.find(',');
  int ix = 0, iy = 0;
  if (comma == std::string::npos || !parse_int(std::string_view(text).substr(0, comma), ix) ||
      !parse_int(std::string_view(text).substr(comma + 1), iy)) {
    throw ConfigError(
        "--cell " + printable(text) +
        ": expected IX,IY (the grid indices of trials.csv's ix, iy), e.g. --cell -4,0");
  }
  return {ix, iy};
}

CellReplay prepare_cell_replay(const std::string& dir, const std::string& cell,
                               const std::string& controller) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ConfigError("--from " + dir +
                      ": no such directory; give the --out directory of a `reflexgrasp grid` run");
  }
  CellReplay r;
  r.scenario_path = (fs::path(dir) / "scenario.yaml").string();
  if (!fs::exists(r.scenario_path, ec)) {
    throw ConfigError("--from " + dir +
                      ": no scenario.yaml, so not a grid study's directory; give the --out "
                      "directory of a `reflexgrasp grid` run");
  }
  // the study's effective scenario, every key as it ran (what grid_study.cc wrote)
  const std::string path = r.scenario_path;
  r = prepare_scenario_cell(load_scenario(path), path, cell, controller);
  // a partial (killed) study has a torn last line at most: read_trials_csv drops it
  for (TrialRecord& row : read_trials_csv((fs::path(dir) / "trials.csv").string())) {
    if (row.controller == controller && row.cell == r.cell.cell) r.recorded = std::move(row);
  }
  return r;
}

CellReplay prepare_scenario_cell(const Scenario& scenario, const std::string& path,
                                 const std::string& cell, const std::string& controller) {
  CellReplay r;
  r.scenario_path = path;
  r.scenario = scenario;
  const auto [ix, iy] = parse_cell(cell);
  const StudyInfo info = grid_study_info(r.scenario, "", {});
  if (!GridCells(r.scenario.grid).find(ix, iy, &r.cell)) {
    throw ConfigError("--cell " + cell + ": outside the study's grid; " + r.scenario_path +
                      " has ix " + std::to_string(info.ix_min) + ".." +
                      std::to_string(info.ix_max) + ", iy " + std::to_string(info.iy_min) + ".." +
                      std::to_string(info.iy_max));
  }
  try {
    r.spec.kind = controller_kind(controller);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("--controller: ") + e.what());
  }
  r.spec.offset = {r.cell.dx, r.cell.dy};
  r.spec.seed = trial_seed(r.scenario.seed, r.spec.kind, r.cell.cell);
  return r;
}

TrialRecord replayed_record(const CellReplay& replay, const TrialResult& result) {
  TrialRecord rec = result.record;
  rec.cell = replay.cell.cell;
  rec.ix = replay.cell.ix;
  rec.iy = replay.cell.iy;
  return rec;
}

}  // namespace rg
