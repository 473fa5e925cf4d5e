#pragma once
// A grid study judged against a reference summary.json kept in the repository (grid --expect):
// the verdict a CI job gates on. Each controller's success set may grow or shrink by up to a
// tolerance in cells; a move beyond it, a controller the reference has and the study has not, or
// a set the reference had bounded that now touches the grid's border fails. The ratios follow
// from the areas (within the tolerance when both areas are) and are printed beside them.

#include <string>
#include <vector>

#include "results/study_summary.h"

namespace rg {

struct VerdictCheck {
  std::string name;  // "baseline area", "baseline bounded", "partial / baseline"
  bool ok = true;
  bool gates = true;  // false: shown for information (the ratios)
  std::string text;   // one line: what was measured against what was expected
};

struct StudyVerdict {
  std::string reference;  // the reference file, as given
  int tolerance_cells = 1;
  std::vector<VerdictCheck> checks;

  bool ok() const;
  int failures() const;
};

// Before a study: refuses (ConfigError naming `reference`) a reference that is not a grid study's
// summary.json or describes another grid than `info`'s.
void check_reference(const std::string& reference_text, const std::string& reference,
                     const StudyInfo& info);

// Judges `summary` against the summary.json text `reference_text` (read from `reference`).
// Throws ConfigError naming `reference` when it is not a grid study's summary or describes
// another grid (step or extents): comparing areas across grids would measure the grid.
StudyVerdict judge_study(const StudySummary& summary, const std::string& reference_text,
                         const std::string& reference, int tolerance_cells);

// One line per check, "expect: <text>: ok|MOVED".
void print_verdict(std::FILE* out, const StudyVerdict& verdict);

}  // namespace rg
