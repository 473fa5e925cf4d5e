#include "study/study_sweep.h"

#include <filesystem>

#include "core/dir_lock.h"
#include "core/error.h"
#include "core/output_path.h"
#include "scenario/scenario_loader.h"

namespace rg {

GridStudyReport run_sweep_variant(const SweepVariant& variant, const GridStudyOptions& base) {
  // the sweep's own directory, once a variant has created it: one writer for the whole sweep
  std::error_code ec;
  if (std::filesystem::is_directory(base.out_dir, ec)) lock_results_dir(base.out_dir, "--out");
  check_loadable(variant.scenario, variant.name);  // what the sweep writes, its loader accepts
  GridStudyOptions o = base;
  o.out_dir = (std::filesystem::path(base.out_dir) / variant.name).string();
  o.progress_label = variant.name;
  return run_grid_study(variant.scenario, o);
}

void check_sweep_dir(const std::string& out_dir, const std::string& flag, ResultsKind kind) {
  check_output_dir(out_dir, flag);
  // a sweep keeps its variants in sub-directories: a directory of another kind (a grid study's
  // trials.csv at the top, another sweep's variants) must not be mixed with
  check_results_kind(out_dir, kind, flag);
  std::error_code ec;
  if (std::filesystem::is_directory(out_dir, ec)) lock_results_dir(out_dir, flag);
}

Scenario with_overrides(const Scenario& s, const std::vector<std::string>& overrides,
                        const std::string& origin) {
  Scenario out = s;
  for (const std::string& o : overrides) apply_override(out, o);
  validate_scenario(out, origin);
  return out;
}

}  // namespace rg
