#pragma once
// A results directory, validated then claimed (docs/cli.md "Bad input"): everything that can refuse
// it is checked before the first write, and the directory becomes a study's (scenario.yaml
// written, a killed run's torn last row cut) only when its first output is written. A refused or
// failed run therefore leaves the directory byte-identical.

#include <string>
#include <vector>

#include "results/study_summary.h"
#include "trial/trial_record.h"

namespace rg {

// A row's cell as the study numbers it: inside the grid, its index and its dx_mm, dy_mm those of
// (ix, iy). Throws ConfigError "where: problem; fix: `fix`".
void check_row_cell(const TrialRecord& row, const StudyInfo& info, const std::string& where,
                    const std::string& fix);

class StudyDirectory {
 public:
  // Reads DIR without writing, locked first when it exists (core/dir_lock.h: one writer per
  // directory; claim() locks a new one). Throws ConfigError for another kind's results, a
  // study file that is not a regular file or a trials.csv it cannot append to, and (naming the file
  // and the fix) for: a path that cannot be a directory (check_output_dir), a scenario.yaml of
  // another scenario, trials without a scenario.yaml, a trials.csv with a wrong header or a
  // malformed line, a row naming an unknown controller, a (controller, cell) twice, or a cell
  // outside `info`'s grid.
  StudyDirectory(std::string dir, std::string effective_scenario, const StudyInfo& info,
                 const std::string& flag = "--out");

  // The rows already in trials.csv (a torn last line excluded).
  const std::vector<TrialRecord>& rows() const { return rows_; }
  // Creates DIR, writes scenario.yaml and cuts a torn last row; once.
  void claim();
  bool claimed() const { return claimed_; }
  const std::string& dir() const { return dir_; }

 private:
  void claim_created();  // claim()'s writes, once DIR exists
  // the constructor's stages: the files a study writes usable, scenario.yaml this study's, the
  // rows valid (each controller known, each cell once and inside `info`'s grid)
  void check_study_files() const;
  void check_scenario_file();
  void read_rows(const StudyInfo& info);

  std::string dir_, effective_, flag_;
  std::vector<TrialRecord> rows_;
  bool has_scenario_ = false, claimed_ = false, locked_ = false;
};

}  // namespace rg
