#include "experiment/study_directory.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "core/output_path.h"
#include "experiment/trial_csv.h"

namespace rg {

namespace fs = std::filesystem;

StudyDirectory::StudyDirectory(std::string dir, std::string effective_scenario,
                               const StudyInfo& info, const std::string& flag)
    : dir_(std::move(dir)), effective_(std::move(effective_scenario)) {
  check_output_dir(dir_, flag);
  const fs::path yaml = fs::path(dir_) / "scenario.yaml";
  const std::string csv = (fs::path(dir_) / "trials.csv").string();
  std::error_code ec;
  has_scenario_ = fs::exists(yaml, ec);
  if (has_scenario_) {
    if (!fs::is_regular_file(yaml, ec)) {
      throw ConfigError(yaml.string() + ": not a regular file; fix: use another " + flag);
    }
    std::ifstream in(yaml);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str() != effective_) {
      throw ConfigError(yaml.string() +
                        ": this directory holds a study of a different scenario; fix: use "
                        "another " +
                        flag + " or delete the directory to start over");
    }
  }
  // a torn last row is tolerated here (a killed run) and cut only at claim()
  TornTail torn;
  if (fs::exists(csv, ec) && !fs::is_regular_file(csv, ec)) {
    throw ConfigError(csv + ": not a regular file; fix: use another " + flag);
  }
  rows_ = read_trials_csv(csv, &torn);
  if (!has_scenario_ && (!rows_.empty() || torn.present)) {
    throw ConfigError(csv +
                      ": trials without a scenario.yaml beside them (whose study?); fix: "
                      "use another " +
                      flag + " or delete the directory");
  }
  std::set<std::pair<std::string, int>> seen;
  for (const TrialRecord& r : rows_) {
    const std::string where =
        csv + ": controller '" + r.controller + "' cell " + std::to_string(r.cell);
    try {
      controller_kind(r.controller);
    } catch (const ConfigError&) {
      throw ConfigError(where + ": unknown controller (expected baseline|partial|full); fix: " +
                        "delete the row or use another " + flag);
    }
    if (!seen.insert({r.controller, r.cell}).second) {
      throw ConfigError(where + " appears twice; fix: delete one of the rows or use another " +
                        flag);
    }
    if (r.ix < info.ix_min || r.ix > info.ix_max || r.iy < info.iy_min || r.iy > info.iy_max) {
      throw ConfigError(where + " lies outside the grid; fix: use another " + flag);
    }
  }
}

void StudyDirectory::claim() {
  if (claimed_) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw ConfigError(dir_ + ": cannot create the output directory: " + ec.message());
  if (!has_scenario_) {
    write_file_atomically((fs::path(dir_) / "scenario.yaml").string(), effective_);
  }
  truncate_torn_tail((fs::path(dir_) / "trials.csv").string());
  claimed_ = true;
}

}  // namespace rg
