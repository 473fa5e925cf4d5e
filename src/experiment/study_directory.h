#pragma once
// A results directory, validated then claimed (README "Bad input"): everything that can refuse
// it is checked before the first write, and the directory becomes a study's (scenario.yaml
// written, a killed run's torn last row cut) only when its first output is written. A refused or
// failed run therefore leaves the directory byte-identical.

#include <string>
#include <vector>

#include "experiment/study_summary.h"
#include "experiment/trial_record.h"

namespace rg {

class StudyDirectory {
 public:
  // Reads DIR without writing. Throws ConfigError (naming the file and the fix) for: a path that
  // cannot be a directory (check_output_dir), a scenario.yaml of another scenario, trials
  // without a scenario.yaml, a trials.csv with a wrong header or a malformed line, a row naming
  // an unknown controller, a (controller, cell) twice, or a cell outside `info`'s grid.
  StudyDirectory(std::string dir, std::string effective_scenario, const StudyInfo& info,
                 const std::string& flag = "--out");

  // The rows already in trials.csv (a torn last line excluded).
  const std::vector<TrialRecord>& rows() const { return rows_; }
  // Creates DIR, writes scenario.yaml and cuts a torn last row; once.
  void claim();
  bool claimed() const { return claimed_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, effective_;
  std::vector<TrialRecord> rows_;
  bool has_scenario_ = false, claimed_ = false;
};

}  // namespace rg
