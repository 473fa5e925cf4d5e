#pragma once
// A study made of grid studies: one per variant of a scenario (a loop rate, a latency, a seeded
// repeat, a candidate parameter set). Each variant is a whole grid study in DIR/<name>, run by
// run_grid_study, so the sweeps inherit its --jobs independence, its resume after a kill and its
// refusal of a directory holding another study, and every variant can be replayed
// (`run --from DIR/<name> --cell IX,IY --controller C`).

#include <string>
#include <vector>

#include "results/results_dir.h"
#include "scenario/scenario.h"
#include "study/grid_study.h"

namespace rg {

struct SweepVariant {
  std::string name;   // sub-directory and progress label, e.g. "controller_30hz"
  Scenario scenario;  // the study's scenario with the variant's changes
};

// Runs one variant's grid study into `base.out_dir`/`variant.name`; the other options (jobs,
// controllers, progress) are `base`'s.
GridStudyReport run_sweep_variant(const SweepVariant& variant, const GridStudyOptions& base);

// Refuses (ConfigError naming `flag`) a sweep's --out before anything is run: a path that cannot
// be a directory, or one holding results of another kind than `kind` (a plain grid study, another
// sweep's). An existing directory is locked (core/dir_lock.h) for the rest of the process.
void check_sweep_dir(const std::string& out_dir, const std::string& flag, ResultsKind kind);

// Applies "key=value" overrides to a copy of `s` and validates it (ConfigError naming `origin`).
Scenario with_overrides(const Scenario& s, const std::vector<std::string>& overrides,
                        const std::string& origin);

}  // namespace rg
