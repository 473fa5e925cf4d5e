#include "results/results_dir.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string_view>

#include "core/error.h"
#include "core/output_path.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

// a study's file, as its writer makes it: a regular file (a directory of that name is not)
bool has(const fs::path& dir, const char* name) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / name, ec));
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  return line;
}

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// a sweep still running has only its variants' directories: name them by the sweep's prefixes
ResultsKind kind_of_variants(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_directory(ec)) continue;
    const std::string name = entry.path().filename().string();
    if (name == "evals") return ResultsKind::kTune;
    if (!has(entry.path(), "scenario.yaml")) continue;
    if (starts_with(name, "repeat_")) return ResultsKind::kProbability;
    if (name == "nominal" || starts_with(name, "controller_") || starts_with(name, "sensor_") ||
        starts_with(name, "latency_")) {
      return ResultsKind::kBandwidth;
    }
  }
  return ResultsKind::kNone;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec;
}

}  // namespace

const char* results_kind_name(ResultsKind kind) {
  switch (kind) {
    case ResultsKind::kGrid:
      return "grid study";
    case ResultsKind::kClutter:
      return "clutter study";
    case ResultsKind::kBandwidth:
      return "bandwidth sweep";
    case ResultsKind::kProbability:
      return "prob sweep";
    case ResultsKind::kTune:
      return "tune run";
    case ResultsKind::kNone:
      break;
  }
  return "";
}

ResultsKind results_kind(const std::string& dir_name) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return ResultsKind::kNone;
  if (has(dir, "tune.json") || has(dir, "tune.csv") || has(dir, "tuned.yaml")) {
    return ResultsKind::kTune;
  }
  if (has(dir, "bandwidth.json") || has(dir, "bandwidth.csv")) return ResultsKind::kBandwidth;
  if (has(dir, "prob_summary.json") || has(dir, "prob_cells.csv")) {
    return ResultsKind::kProbability;
  }
  if (has(dir, "trials.csv")) {
    // the first columns of each writer's header (src/results/trial_csv.h, clutter_study.h)
    const std::string header = first_line(dir / "trials.csv");
    if (starts_with(header, "scene,attempt,")) return ResultsKind::kClutter;
    return ResultsKind::kGrid;
  }
  if (has(dir, "summary.json") || has(dir, "scenario.yaml")) {
    // a clutter study's summary names its attempts; a grid study's its grid
    std::ifstream in(dir / "summary.json", std::ios::binary);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (json.find("\"per_object\"") != std::string::npos) return ResultsKind::kClutter;
    return ResultsKind::kGrid;
  }
  return kind_of_variants(dir);
}

void check_results_kind(const std::string& dir, ResultsKind want, const std::string& flag) {
  const ResultsKind got = results_kind(dir);
  if (got == ResultsKind::kNone || got == want) return;
  throw ConfigError(flag + " " + printable(dir, 200) + ": holds a " + results_kind_name(got) +
                    ", not a " + results_kind_name(want) + "'s results; fix: give a new " +
                    "directory (or that " + results_kind_name(want) + "'s own, to resume it)");
}

std::string enclosing_results_dir(const std::string& path) {
  fs::path p = fs::path(path).lexically_normal();
  if (p.is_relative()) p = fs::path(".") / p;
  std::error_code ec;
  p = fs::weakly_canonical(p, ec);
  if (ec) return "";
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    if (results_kind(a.string()) != ResultsKind::kNone) return a.string();
    if (a == a.parent_path()) break;
  }
  return "";
}

void check_single_output(const std::string& path, const std::string& flag,
                         const std::vector<std::string>& inputs, bool force,
                         const std::string& force_flag) {
  check_output_file(path, flag);
  // one file is written, into a directory that exists: none is created for it
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw ConfigError(flag + " " + printable(path, 200) + ": directory " +
                      printable(parent.string(), 200) +
                      " does not exist; fix: create it or give a path in an existing directory");
  }
  for (const std::string& input : inputs) {
    if (!input.empty() && same_file(path, input)) {
      throw ConfigError(flag + " " + printable(path, 200) + ": is an input of this command (" +
                        printable(input, 200) + "); fix: give another file name");
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // a new file
  const std::string study = enclosing_results_dir(path);
  if (!study.empty()) {
    throw ConfigError(flag + " " + printable(path, 200) + ": would replace a file of the " +
                      results_kind_name(results_kind(study)) + " in " + printable(study, 200) +
                      "; fix: give a file name outside it");
  }
  if (!force) {
    throw ConfigError(flag + " " + printable(path, 200) + ": exists; fix: " +
                      (force_flag.empty()
                           ? std::string("give another file name")
                           : "add " + force_flag + " to replace it, or give another file name"));
  }
}

void check_plain_output_dir(const std::string& dir, const std::string& flag,
                            const std::vector<std::string>& inputs) {
  check_output_dir(dir, flag);
  const ResultsKind kind = results_kind(dir);
  if (kind != ResultsKind::kNone) {
    throw ConfigError(flag + " " + printable(dir, 200) + ": holds a " + results_kind_name(kind) +
                      "; fix: give a new directory");
  }
  for (const std::string& input : inputs) {
    if (!input.empty() && same_file(dir, input)) {
      throw ConfigError(flag + " " + printable(dir, 200) + ": is an input of this command; " +
                        "fix: give another directory");
    }
  }
}

}  // namespace rg
