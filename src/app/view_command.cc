// reflexgrasp view: the live viewer (render/viewer.h) on one trial: a scenario's own, a cell of
// the study a scenario defines, or a cell of a finished study replayed from its directory. The
// trial is run by the same GraspTrialRunner as `grid`, so its row is the study's.

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "render/controller_overlay.h"
#include "render/viewer.h"
#include "results/results_dir.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "study/cell_replay.h"

namespace rg::app {
namespace {

struct ViewArgs {
  ScenarioArgs scenario;
  std::string from, cell, controller;
  std::string layout = "scene";
  ViewerOptions viewer;
  bool force = false;
};

// The trial to show: with a cell, its replay (and the study's row, when there is one).
std::optional<CellReplay> choose_trial(const ViewArgs& a, Scenario& s, GraspRunSpec& spec) {
  if (!a.from.empty()) {
    if (!a.scenario.scenario.empty() || !a.scenario.overrides.empty()) {
      throw ConfigError("--scenario/--set: not with --from (DIR/scenario.yaml is what is shown)");
    }
    if (a.cell.empty() || a.controller.empty()) {
      throw ConfigError("--from: needs --cell IX,IY and --controller baseline|partial|full");
    }
    CellReplay r = prepare_cell_replay(a.from, a.cell, a.controller);
    s = r.scenario;
    spec = r.spec;
    return r;
  }
  if (a.scenario.scenario.empty()) {
    throw ConfigError(
        "view: give --scenario FILE [--cell IX,IY --controller NAME], or --from "
        "DIR --cell IX,IY --controller NAME");
  }
  s = load_scenario(a.scenario.scenario, a.scenario.overrides);
  if (a.cell.empty() != a.controller.empty()) {
    throw ConfigError(
        "--cell and --controller: give both (a cell of the scenario's grid study) "
        "or neither (the scenario's own trial)");
  }
  if (a.cell.empty()) {
    spec = {controller_kind(s.controller.kind), s.object.offset, s.seed};
    return std::nullopt;
  }
  CellReplay r = prepare_scenario_cell(s, a.scenario.scenario, a.cell, a.controller);
  spec = r.spec;
  return r;
}

int view(ViewArgs& a) {
  Scenario s;
  GraspRunSpec spec;
  const std::optional<CellReplay> replay = choose_trial(a, s, spec);
  ViewerOptions& v = a.viewer;
  v.layout = parse_layout(a.layout);
  v.tof_max_range = s.sensors.tof_max_range;
  if (v.screenshot_after >= 0 && v.screenshot.empty()) {
    throw ConfigError("--screenshot-after: needs --screenshot FILE.png");
  }
  if (!v.screenshot.empty()) {
    check_single_output(v.screenshot, "--screenshot",
                        scenario_inputs(a.scenario.scenario, s.model.scene), a.force);
  }

  GraspStatus live;
  Viewer viewer(v, overlay_from(live));
  const ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  int code = 0;
  for (bool again = true; again;) {
    TrialResult r;
    const auto start = std::chrono::steady_clock::now();
    try {
      r = runner.run(
          spec.kind, spec.offset, spec.seed, [&](const TrialTick& t) { live = t.status; },
          [&](SimBackend& b) { viewer.attach(b); });
    } catch (const Viewer::Restart&) {
      continue;
    } catch (const Viewer::Closed&) {
      std::printf("window closed before the trial ended\n");
      break;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("viewer: %.2f s simulated in %.2f s (%.2fx real time)\n", r.simulated, wall,
                r.simulated / wall);
    print_grasp_outcome(stdout, r);
    std::string summary = std::string("outcome: ") + to_string(r.record.outcome);
    code = r.record.outcome == TrialOutcome::kSimFault ? 1 : 0;
    if (replay) {
      const std::string row = format_trial_row(replayed_record(*replay, r));
      std::printf("%s\n%s\n", trial_csv_header().c_str(), row.c_str());
      if (replay->recorded) {
        const bool same = format_trial_row(*replay->recorded) == row;
        std::printf("%s\n", same ? "matches trials.csv"
                                 : "DIFFERS from trials.csv (the physics is deterministic: a bug)");
        summary += same ? ", the row of trials.csv" : ", DIFFERS from trials.csv";
        if (!same) code = 1;
      }
    }
    again = viewer.after_run(summary);
  }
  if (!v.screenshot.empty()) {
    std::printf("%s %s\n", viewer.screenshot_taken() ? "wrote" : "no screenshot (window closed):",
                v.screenshot.c_str());
  }
  if (viewer.frames() > 0) {
    std::printf("viewer: %d frames at %dx%d, %.1f ms each to draw (%.1f fps)\n", viewer.frames(),
                v.width, v.height, 1e3 * viewer.paint_seconds() / viewer.frames(),
                viewer.frames() / viewer.paint_seconds());
  }
  return code;
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  ViewerOptions& v = args->viewer;
  auto* cmd = app.add_subcommand("view", "watch a trial live in a window (GLFW; keys on screen)");
  add_scenario_options(cmd, args->scenario, false);
  cmd->add_option("--from", args->from, "a grid study's directory: show one of its trials");
  cmd->add_option("--cell", args->cell, "the study's cell, IX,IY as in trials.csv's ix, iy");
  cmd->add_option("--controller", args->controller, "with --cell: baseline | partial | full");
  cmd->add_option("--width", v.width, "window width [px]")
      ->capture_default_str()
      ->check(CLI::Range(64, 8192));
  cmd->add_option("--height", v.height, "window height [px]")
      ->capture_default_str()
      ->check(CLI::Range(64, 8192));
  cmd->add_option("--speed", v.speed, "simulated seconds per second (0.1: ten times slower)")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 100.0));
  cmd->add_flag("!--unpaced", v.paced,
                "as fast as it draws: a frame every 1/fps simulated seconds");
  cmd->add_option("--fps", v.fps, "frames per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--samples", v.samples, "anti-aliasing samples (0 draws faster in software GL)")
      ->capture_default_str()
      ->check(CLI::Range(0, 16));
  cmd->add_option("--camera", v.view.camera, "start with this model camera (front, side, hand)");
  cmd->add_option("--layout", args->layout, "scene | scene+hand (hand close-up and strip chart)")
      ->capture_default_str();
  cmd->add_flag("--paused", v.start_paused, "start paused (Space runs, Right steps)");
  cmd->add_flag("--force", args->force, "replace an existing --screenshot file (never a study's)");
  cmd->add_option("--screenshot", v.screenshot,
                  "write the window as a PNG (see --screenshot-after)");
  cmd->add_option("--screenshot-after", v.screenshot_after,
                  "take it after N physics steps (default: when the trial ends)")
      ->check(CLI::Range(0L, 1000000000L));
  cmd->add_flag("--exit-at-end", v.exit_at_end,
                "close when the trial ends (default: show its end until Esc or Backspace)");
  cmd->footer(
      "The trial is the one `run` or `grid` simulates; the viewer only watches it (pacing and\n"
      "pausing happen between physics steps), so with --cell the row printed at the end is the\n"
      "study's, and with --from it is compared with DIR/trials.csv (exit 1 if it differs).\n"
      "Without a display: one line on stderr, exit 2 (run under xvfb-run for a headless check).");
  cmd->callback([args, &exit_code] { exit_code = view(*args); });
}

}  // namespace rg::app
