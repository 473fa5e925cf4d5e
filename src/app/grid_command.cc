#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "app/cell_videos.h"
#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/input_file.h"
#include "render/gl_context.h"
#include "results/ci_report.h"
#include "results/results_dir.h"
#include "results/study_verdict.h"
#include "scenario/scenario_loader.h"
#include "study/grid_shards.h"
#include "study/grid_study.h"

namespace rg::app {

namespace {

struct GridArgs {
  ScenarioArgs scenario;
  std::string controllers;
  int jobs = 1;
  std::string out;
  bool quiet = false;
  std::string shard;
  bool allow_large = false;
  int videos = 0;
  bool adaptive = false;
  std::string expect, junit, summary_md;
  int tolerance = 1;
  bool force = false;
};

// The reference, the report paths and the GL context are checked before the first trial;
// returns the reference's text ("" without --expect).
std::string check_grid_inputs(const GridArgs& args, const Scenario& s) {
  std::string reference_text;
  if (!args.expect.empty()) {
    reference_text = read_input_file(args.expect, "--expect");
    const std::vector<std::string> names = args.controllers.empty()
                                               ? s.grid.controllers
                                               : split_list(args.controllers, "--controllers");
    check_reference(reference_text, args.expect, grid_study_info(s, args.scenario.scenario, names));
  }
  std::vector<std::string> inputs = scenario_inputs(args.scenario.scenario, s.model.scene);
  if (!args.expect.empty()) inputs.push_back(args.expect);
  if (!args.junit.empty()) check_single_output(args.junit, "--junit", inputs, args.force);
  if (!args.summary_md.empty()) {
    check_single_output(args.summary_md, "--summary-md", inputs, args.force);
  }
  // --videos: a machine that cannot render says so before the study, not after it
  if (args.videos > 0) {
    const GlContext probe(select_gl_backend());
  }
  return reference_text;
}

GridStudyOptions grid_options(const GridArgs& args) {
  GridStudyOptions o;
  o.scenario_name = args.scenario.scenario;
  o.controllers = split_list(args.controllers, "--controllers");
  o.jobs = args.jobs;
  o.out_dir = args.out;
  o.progress = !args.quiet;
  o.allow_large = args.allow_large;
  o.adaptive = args.adaptive;
  if (!args.shard.empty()) std::tie(o.shard_index, o.shard_count) = parse_shard(args.shard);
  return o;
}

void print_grid_report(const GridStudyReport& report, const GridStudyOptions& o) {
  print_summary_table(stdout, report.summary);
  print_speed_report(stdout, report, o.jobs);
  for (const auto& a : report.adaptive) {
    std::printf("adaptive: %s evaluated %zu of %zu cells in %d waves\n", a.controller.c_str(),
                a.evaluated, a.cells, a.waves);
  }
  if (!report.adaptive.empty()) {
    std::printf(
        "adaptive: a success not 8-connected to the nominal cell's set is never run "
        "(scripts/adaptive-check.sh compares with the exhaustive sweep)\n");
  }
  std::printf("wrote %s/{trials.csv,summary.json,grid.png,grid.svg,scenario.yaml}\n",
              o.out_dir.c_str());
}

// --expect's verdict and the CI reports; the exit code: 3 when an area moved, else 0
int write_grid_verdict(const GridArgs& args, const GridStudyReport& report,
                       const std::string& reference_text, const GridStudyOptions& o) {
  std::optional<StudyVerdict> verdict;
  if (!args.expect.empty()) {
    verdict = judge_study(report.summary, reference_text, args.expect, args.tolerance);
    print_verdict(stdout, *verdict);
  }
  const StudyVerdict* judged = verdict ? &*verdict : nullptr;
  if (!args.junit.empty()) {
    // the suite is the scenario's name ("grid.grid_cup"), not its path
    const std::string suite = std::filesystem::path(o.scenario_name).stem().string();
    write_file_atomically(args.junit, junit_report(report.summary, judged, suite));
    std::printf("wrote %s\n", args.junit.c_str());
  }
  if (!args.summary_md.empty()) {
    write_file_atomically(args.summary_md,
                          markdown_summary(report.summary, judged, o.out_dir + "/grid.png"));
    std::printf("wrote %s\n", args.summary_md.c_str());
  }
  if (!verdict || verdict->ok()) return 0;
  std::fprintf(stderr,
               "reflexgrasp: expect: %d of the areas moved beyond %d cells of %s (the lines "
               "above); fix: find why, or keep this study's summary.json as the reference\n",
               verdict->failures(), args.tolerance, args.expect.c_str());
  return 3;
}

}  // namespace

void add_grid_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GridArgs>();
  auto* cmd = app.add_subcommand(
      "grid", "the grid success-area study (Fig. 6): every controller on every cell");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--controllers", args->controllers,
                  "comma-separated, e.g. baseline,partial,full (default: grid.controllers)");
  cmd->add_option("--jobs", args->jobs, "parallel trials (one MuJoCo data each)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "output directory (trials.csv, summary.json, grid.png)")
      ->required();
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->add_flag("--allow-large", args->allow_large,
                "run a study of more than 100000 trials (refused without it)");
  cmd->add_flag("--adaptive", args->adaptive,
                "grow each success set from the nominal cell, running only cells next to a "
                "success, until a ring of failures closes it (not with --shard)");
  cmd->add_option("--shard", args->shard,
                  "K/N: run only every N-th trial from the K-th (join shards with `merge`)");
  cmd->add_option("--videos", args->videos,
                  "then render K trials to OUT/videos/ (failures nearest the nominal location; "
                  "scene+hand layout)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--expect", args->expect,
                  "a reference summary.json (of a study of the same grid): exit 3 when an area "
                  "moves beyond --tolerance cells, or a bounded set touches the border");
  cmd->add_option("--tolerance", args->tolerance,
                  "--expect: cells an area may move and still pass (default 1)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--junit", args->junit,
                  "also write a JUnit XML report (one test case per --expect check, else per "
                  "controller)");
  cmd->add_option("--summary-md", args->summary_md,
                  "also write a Markdown summary: a row per controller, the ratios, the figure");
  cmd->add_flag("--force", args->force,
                "replace an existing --junit or --summary-md file (never a study's)");
  cmd->callback([args, &exit_code] {
    const Scenario s = load_scenario(args->scenario.scenario, args->scenario.overrides);
    const std::string reference_text = check_grid_inputs(*args, s);
    const GridStudyOptions o = grid_options(*args);
    const GridStudyReport report = run_grid_study(s, o);
    print_grid_report(report, o);
    exit_code = write_grid_verdict(*args, report, reference_text, o);
    if (args->videos > 0) {
      VideoOptions v;
      v.layout = Layout::kSceneHand;
      if (render_cell_videos(o.out_dir, args->videos, v, stdout) > 0) exit_code = 1;
    }
  });
}

void add_merge_command(CLI::App& app, int& exit_code) {
  struct Args {
    std::vector<std::string> shards;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "merge", "join the directories of a sharded grid study into the single-run outputs");
  cmd->add_option("shards", args->shards, "the shard directories (grid --shard K/N --out DIR)")
      ->required();
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->callback([args, &exit_code] {
    const StudySummary summary = merge_grid_studies(args->shards, args->out);
    print_summary_table(stdout, summary);
    std::printf("wrote %s/{trials.csv,summary.json,grid.png,grid.svg,scenario.yaml}\n",
                args->out.c_str());
    exit_code = 0;
  });
}

}  // namespace rg::app
