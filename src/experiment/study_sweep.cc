#include "experiment/study_sweep.h"

#include <filesystem>

#include "core/error.h"
#include "core/output_path.h"
#include "scenario/scenario_loader.h"

namespace rg {

GridStudyReport run_sweep_variant(const SweepVariant& variant, const GridStudyOptions& base) {
  GridStudyOptions o = base;
  o.out_dir = (std::filesystem::path(base.out_dir) / variant.name).string();
  o.progress_label = variant.name;
  return run_grid_study(variant.scenario, o);
}

void check_sweep_dir(const std::string& out_dir, const std::string& flag) {
  check_output_dir(out_dir, flag);
  // a sweep keeps its variants in sub-directories; a grid study's files at the top mean the user
  // pointed it at a grid study's directory, which it must not mix with
  if (std::filesystem::exists(std::filesystem::path(out_dir) / "trials.csv")) {
    throw ConfigError(flag + " " + out_dir +
                      ": holds a grid study (trials.csv); fix: give a new or a sweep's directory");
  }
}

Scenario with_overrides(const Scenario& s, const std::vector<std::string>& overrides,
                        const std::string& origin) {
  Scenario out = s;
  for (const std::string& o : overrides) apply_override(out, o);
  validate_scenario(out, origin);
  return out;
}

}  // namespace rg
