#include "study/grid_shards.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/output_path.h"
#include "results/model_files_json.h"
#include "results/study_directory.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/grid_study.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

// What the shards hold together, read one shard at a time.
struct ShardRows {
  std::string effective;  // the scenario.yaml every shard must hold byte for byte
  std::string scenario_name;
  std::vector<std::string> controllers;
  std::vector<ModelFileEntry> model_files;
  std::vector<TrialRecord> rows;
  std::map<std::pair<std::string, int>, std::string> row_shard;  // (controller, cell) -> shard
};

bool same_model_files(const std::vector<ModelFileEntry>& a, const std::vector<ModelFileEntry>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.path == y.path && x.bytes == y.bytes && x.fnv1a64 == y.fnv1a64;
  });
}

void check_out_is_no_shard(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw ConfigError("merge: give the shard directories to join");
  check_output_dir(out_dir, "merge --out");
  for (const auto& dir : shard_dirs) {
    std::error_code ec;
    if (fs::equivalent(dir, out_dir, ec)) {
      throw ConfigError("merge --out " + out_dir + ": is also a shard given to merge (" + dir +
                        "); fix: give a new directory to --out");
    }
  }
}

// The shard's scenario and summary: the same study as the first shard, its controllers added.
void read_shard_summary(const std::string& dir, const std::string& first, ShardRows& all) {
  const fs::path yaml = fs::path(dir) / "scenario.yaml";
  if (read_input_file(yaml.string(), "merge: shard file") != all.effective) {
    throw ConfigError(yaml.string() + ": a different scenario than " + first +
                      "; merge only the shards of one study");
  }
  const fs::path summary = fs::path(dir) / "summary.json";
  const auto json =
      nlohmann::json::parse(read_input_file(summary.string(), "merge: shard file"), nullptr, false);
  if (json.is_discarded() || !json.is_object() || !json.contains("scenario") ||
      !json["scenario"].is_string() || !json.contains("controllers") ||
      !json["controllers"].is_object()) {
    throw ConfigError(summary.string() +
                      ": missing, corrupt or of the wrong shape (a string \"scenario\", an "
                      "object \"controllers\"); fix: re-run that shard");
  }
  all.scenario_name = json["scenario"].get<std::string>();
  // the shards ran one model: the same files, byte for byte (by their hash)
  std::vector<ModelFileEntry> files = model_files_from_json(json, summary.string());
  if (dir != first && !same_model_files(files, all.model_files)) {
    throw ConfigError(summary.string() + ": its \"model_files\" differ from " + first +
                      "'s (the shards read different model files); fix: run every shard on the " +
                      "same model files");
  }
  all.model_files = std::move(files);
  // every shard's summary names all the study's controllers, even those it ran no trial of
  for (const auto& [name, value] : json["controllers"].items()) {
    (void)value;
    if (std::find(all.controllers.begin(), all.controllers.end(), name) == all.controllers.end()) {
      all.controllers.push_back(name);
    }
  }
}

// The shard's rows, each (controller, cell) in one shard only: overlaps name both shards.
void read_shard_rows(const std::string& dir, ShardRows& all) {
  const std::string csv = (fs::path(dir) / "trials.csv").string();
  for (TrialRecord& r : read_trials_csv(csv)) {
    const auto [at, fresh] = all.row_shard.emplace(std::make_pair(r.controller, r.cell), dir);
    if (!fresh && at->second == dir) {
      throw ConfigError(csv + ": controller " + r.controller + " cell " + std::to_string(r.cell) +
                        " appears twice; fix: delete one of the rows " +
                        "or re-run that shard (grid --shard K/N)");
    }
    if (!fresh) {
      throw ConfigError("merge: controller " + r.controller + " cell " + std::to_string(r.cell) +
                        " is in both " + at->second + " and " + dir +
                        " (overlapping shards); fix: give each shard of the study once");
    }
    all.rows.push_back(std::move(r));
  }
}

// The whole study's info, every row checked against its cell and every controller complete.
StudySummary summarize_shards(const Scenario& s, ShardRows& all) {
  for (const auto& r : all.rows) {
    if (std::find(all.controllers.begin(), all.controllers.end(), r.controller) ==
        all.controllers.end()) {
      all.controllers.push_back(r.controller);
    }
  }
  for (const std::string& c : all.controllers) controller_kind(c);  // an unknown name is refused
  std::stable_sort(all.controllers.begin(), all.controllers.end(), controller_order_less);
  StudyInfo info = grid_study_info(s, all.scenario_name, all.controllers);
  info.model_files = all.model_files;
  for (const auto& r : all.rows) {
    check_row_cell(r, info,
                   all.row_shard.at({r.controller, r.cell}) + "/trials.csv: controller '" +
                       r.controller + "' cell " + std::to_string(r.cell),
                   "re-run that shard (grid --shard K/N)");
  }
  // duplicates (overlapping shards) are refused before; missing cells show as incomplete
  StudySummary summary = summarize_study(all.rows, info);
  for (const auto& c : summary.controllers) {
    if (!c.complete) {
      throw ConfigError("merge: controller " + c.name + " has " + std::to_string(c.trials) +
                        " of " + std::to_string(c.cells_expected) +
                        " trials; fix: add the missing shard or finish it (grid --shard K/N)");
    }
  }
  std::sort(all.rows.begin(), all.rows.end(), [](const TrialRecord& a, const TrialRecord& b) {
    if (a.controller != b.controller) return controller_order_less(a.controller, b.controller);
    return a.cell < b.cell;
  });
  return summary;
}

// The merged study's directory: a directory of this study's rows may be merged into again;
// any other rows are never replaced.
void write_merged(const std::string& out_dir, const Scenario& s, const ShardRows& all,
                  const StudySummary& summary) {
  StudyDirectory out(out_dir, all.effective, summary.info, "merge --out");
  if (!out.rows().empty()) {
    std::vector<std::string> had, merged;
    for (const auto& r : out.rows()) had.push_back(format_trial_row(r));
    for (const auto& r : all.rows) merged.push_back(format_trial_row(r));
    std::sort(had.begin(), had.end());
    std::sort(merged.begin(), merged.end());
    if (had != merged) {
      throw ConfigError("merge --out " + out_dir +
                        ": holds trials of its own that the merge would replace; fix: give a " +
                        "new directory to --out");
    }
  }
  out.claim();
  const fs::path csv = fs::path(out_dir) / "trials.csv";
  if (fs::exists(csv)) fs::remove(csv);
  {
    TrialCsvWriter writer(out_dir);
    for (const auto& r : all.rows) writer.append(r);
  }
  write_grid_study_outputs(summary, s, out_dir);
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  int k = -1, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> k >> slash >> n) || slash != '/' || n < 1 || k < 0 || k >= n || !in.eof()) {
    throw ConfigError("--shard " + text + ": expected K/N with 0 <= K < N, e.g. --shard 0/4");
  }
  return {k, n};
}

StudySummary merge_grid_studies(const std::vector<std::string>& shard_dirs,
                                const std::string& out_dir) {
  check_out_is_no_shard(shard_dirs, out_dir);
  ShardRows all;
  all.effective =
      read_input_file((fs::path(shard_dirs[0]) / "scenario.yaml").string(), "merge: shard file");
  for (const auto& dir : shard_dirs) {
    read_shard_summary(dir, shard_dirs[0], all);
    read_shard_rows(dir, all);
  }
  const Scenario s = parse_scenario(all.effective, shard_dirs[0] + "/scenario.yaml");
  const StudySummary summary = summarize_shards(s, all);
  write_merged(out_dir, s, all, summary);
  return summary;
}

}  // namespace rg
