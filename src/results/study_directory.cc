#include "results/study_directory.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "control/controller_table.h"
#include "control/grasp_controller_config.h"
#include "core/dir_lock.h"
#include "core/error.h"
#include "core/output_path.h"
#include "results/results_dir.h"
#include "results/trial_csv.h"

namespace rg {

namespace fs = std::filesystem;

void check_row_cell(const TrialRecord& r, const StudyInfo& info, const std::string& where,
                    const std::string& fix) {
  if (r.ix < info.ix_min || r.ix > info.ix_max || r.iy < info.iy_min || r.iy > info.iy_max) {
    throw ConfigError(where + " lies outside the grid; fix: " + fix);
  }
  // the cell's index and offset follow from (ix, iy) as the study numbers and places them
  const long nx = static_cast<long>(info.ix_max) - info.ix_min + 1;
  const long cell = (static_cast<long>(r.iy) - info.iy_min) * nx + (r.ix - info.ix_min);
  if (r.cell != cell) {
    throw ConfigError(where + ": ix " + std::to_string(r.ix) + ", iy " + std::to_string(r.iy) +
                      " is cell " + std::to_string(cell) + " of this grid; fix: " + fix);
  }
  // dx_mm, dy_mm are printed to 0.01 mm: half of that plus the rounding of the product
  for (const auto& [name, index, mm] :
       {std::tuple{"dx_mm", r.ix, r.dx_mm}, {"dy_mm", r.iy, r.dy_mm}}) {
    const double want = index * info.step_mm;
    if (!(std::abs(mm - want) <= 0.0051 + 1e-9 * std::abs(want))) {
      throw ConfigError(where + ": " + name + " " + short_number(mm) + " contradicts its cell (" +
                        short_number(want) + " mm at a step of " + short_number(info.step_mm) +
                        " mm); fix: " + fix);
    }
  }
}

StudyDirectory::StudyDirectory(std::string dir, std::string effective_scenario,
                               const StudyInfo& info, const std::string& flag)
    : dir_(std::move(dir)), effective_(std::move(effective_scenario)), flag_(flag) {
  check_output_dir(dir_, flag);
  check_results_kind(dir_, ResultsKind::kGrid, flag);
  std::error_code ec;
  // one writer: an existing directory is locked before it is read, so what is validated here is
  // what this run appends to
  if (fs::is_directory(dir_, ec)) {
    lock_results_dir(dir_, flag);
    locked_ = true;
  }
  check_study_files();
  check_scenario_file();
  read_rows(info);
}

void StudyDirectory::check_study_files() const {
  // every file the study will write, found unusable now rather than after its trials ran
  std::error_code ec;
  for (const char* name : {"scenario.yaml", "trials.csv", "summary.json", "grid.png", "grid.svg"}) {
    const fs::path p = fs::path(dir_) / name;
    const fs::file_status st = fs::symlink_status(p, ec);
    if (!fs::exists(st)) continue;
    if (!fs::is_regular_file(st)) {
      throw ConfigError(p.string() + ": not a regular file; fix: remove it or use another " +
                        flag_);
    }
    if (std::string(name) == "trials.csv" && ::access(p.c_str(), R_OK | W_OK) != 0) {
      throw ConfigError(p.string() + ": not readable and writable (resume appends to it); fix: " +
                        "chmod u+rw " + p.string() + " or use another " + flag_);
    }
  }
}

void StudyDirectory::check_scenario_file() {
  const fs::path yaml = fs::path(dir_) / "scenario.yaml";
  std::error_code ec;
  has_scenario_ = fs::exists(yaml, ec);
  if (!has_scenario_) return;
  if (!fs::is_regular_file(yaml, ec)) {
    throw ConfigError(yaml.string() + ": not a regular file; fix: use another " + flag_);
  }
  std::ifstream in(yaml);
  std::stringstream text;
  text << in.rdbuf();
  if (text.str() != effective_) {
    throw ConfigError(yaml.string() +
                      ": this directory holds a study of a different scenario; fix: use "
                      "another " +
                      flag_ + " or delete the directory to start over");
  }
}

void StudyDirectory::read_rows(const StudyInfo& info) {
  const std::string csv = (fs::path(dir_) / "trials.csv").string();
  std::error_code ec;
  // a torn last row is tolerated here (a killed run) and cut only at claim()
  TornTail torn;
  if (fs::exists(csv, ec) && !fs::is_regular_file(csv, ec)) {
    throw ConfigError(csv + ": not a regular file; fix: use another " + flag_);
  }
  rows_ = read_trials_csv(csv, &torn);
  if (!has_scenario_ && (!rows_.empty() || torn.present)) {
    throw ConfigError(csv +
                      ": trials without a scenario.yaml beside them (whose study?); fix: "
                      "use another " +
                      flag_ + " or delete the directory");
  }
  std::set<std::pair<std::string, int>> seen;
  for (const TrialRecord& r : rows_) {
    const std::string where =
        csv + ": controller '" + r.controller + "' cell " + std::to_string(r.cell);
    try {
      controller_kind(r.controller);  // names the table's controllers when it refuses
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": " + e.what() + "; fix: delete the row or use another " + flag_);
    }
    if (!seen.insert({r.controller, r.cell}).second) {
      throw ConfigError(where + " appears twice; fix: delete one of the rows or use another " +
                        flag_);
    }
    check_row_cell(r, info, where, "delete the row (it reruns) or use another " + flag_);
  }
}

void StudyDirectory::claim() {
  if (claimed_) return;
  std::error_code ec;
  const bool existed = fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(dir_ + ": cannot create the output directory: " + ec.message());
  try {
    claim_created();
  } catch (...) {
    // a claim that failed (a full disk) leaves no directory it made; only under its own lock,
    // never one another run just made and locked
    if (!existed && locked_) fs::remove(dir_, ec);
    throw;
  }
  claimed_ = true;
}

void StudyDirectory::claim_created() {
  std::error_code ec;
  if (!locked_) {
    // a directory this run created (or found new): locked before its first file, and refused
    // when another run wrote into it after this one looked
    lock_results_dir(dir_, flag_);
    locked_ = true;
    for (const char* name : {"scenario.yaml", "trials.csv"}) {
      if (fs::exists(fs::path(dir_) / name, ec)) {
        throw ConfigError(flag_ + " " + dir_ + ": another run wrote " + name +
                          " here while this one prepared; fix: run again (it resumes that study)" +
                          " or use another " + flag_);
      }
    }
  }
  if (!has_scenario_) {
    write_file_atomically((fs::path(dir_) / "scenario.yaml").string(), effective_);
  }
  truncate_torn_tail((fs::path(dir_) / "trials.csv").string());
}

}  // namespace rg
