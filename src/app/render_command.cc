// reflexgrasp render: a video (and optionally PNG frames) of one run of a scenario.

#include <cstdio>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "render/controller_overlay.h"
#include "render/video_recorder.h"
#include "results/results_dir.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_backend.h"
#include "study/cell_replay.h"
#include "trial/grasp_run.h"

namespace rg::app {
namespace {

struct RenderArgs {
  ScenarioArgs scenario;
  VideoOptions video;
  std::vector<double> lookat;
  std::string layout = "scene";
  std::string cell, controller;  // a cell of the scenario's grid study
  bool force = false;
};

int render(RenderArgs& args) {
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  // the outputs before any work: never an input, never a study's file
  check_single_output(args.video.out, "--out",
                      scenario_inputs(args.scenario.scenario, s.model.scene), args.force);
  if (!args.video.frames_dir.empty()) {
    check_plain_output_dir(args.video.frames_dir, "--frames", {args.scenario.scenario});
  }
  if (!args.lookat.empty()) {
    for (int i = 0; i < 3; ++i) args.video.view.lookat[i] = args.lookat[i];
  }
  args.video.tof_max_range = s.sensors.tof_max_range;
  args.video.layout = parse_layout(args.layout);
  if (args.cell.empty() != args.controller.empty()) {
    throw ConfigError(
        "--cell and --controller: give both (a cell of the scenario's grid study) "
        "or neither (the scenario's own trial)");
  }
  std::optional<CellReplay> cell;
  GraspRunSpec spec{controller_kind(s.controller.kind), s.object.offset, s.seed};
  if (!args.cell.empty()) {
    cell = prepare_scenario_cell(s, args.scenario.scenario, args.cell, args.controller);
    spec = cell->spec;
  }
  // the GL context and the options are checked before the run starts
  GraspStatus live;
  VideoRecorder recorder(args.video, overlay_from(live));
  const TrialResult r = run_grasp(
      s, spec, nullptr, [&](SimBackend& b) { recorder.attach(b); }, &live);
  recorder.finish();
  const VideoOptions& v = args.video;
  std::printf("wrote %s: %d frames, %dx%d at %g fps, %gx slow motion, %.2f s simulated; ",
              v.out.c_str(), recorder.frames(), v.width, v.height, v.fps, v.slowmo, r.simulated);
  print_grasp_outcome(stdout, r);
  if (cell) {
    std::printf("%s\n%s\n", trial_csv_header().c_str(),
                format_trial_row(replayed_record(*cell, r)).c_str());
  }
  return r.record.outcome == TrialOutcome::kSimFault ? 1 : 0;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  VideoOptions& v = args->video;
  auto* cmd = app.add_subcommand("render", "an H.264 MP4 of one run of a scenario (headless)");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--out", v.out, "the MP4 to write")->required();
  cmd->add_option("--frames", v.frames_dir,
                  "also save each frame as PNGs in DIR: colour, depth (16-bit mm), segmentation");
  cmd->add_option("--width", v.width, "video width [px], even")
      ->capture_default_str()
      ->check(CLI::Range(16, 7680));
  cmd->add_option("--height", v.height, "video height [px], even")
      ->capture_default_str()
      ->check(CLI::Range(16, 4320));
  cmd->add_option("--fps", v.fps, "video frame rate")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--slowmo", v.slowmo, "slow-motion factor K (1 = real time)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1000.0));
  auto* camera = cmd->add_option("--camera", v.view.camera, "a camera of the model, by name");
  auto* lookat = cmd->add_option("--lookat", args->lookat, "free camera target x,y,z [m]")
                     ->expected(3)
                     ->delimiter(',')
                     ->check(CLI::Range(-100.0, 100.0));
  auto* distance = cmd->add_option("--distance", v.view.distance, "free camera distance [m]")
                       ->capture_default_str()
                       ->check(CLI::Range(0.01, 100.0));
  auto* azimuth = cmd->add_option("--azimuth", v.view.azimuth, "free camera azimuth [deg]")
                      ->capture_default_str()
                      ->check(CLI::Range(-360.0, 360.0));
  auto* elevation = cmd->add_option("--elevation", v.view.elevation, "free camera elevation [deg]")
                        ->capture_default_str()
                        ->check(CLI::Range(-90.0, 90.0));
  camera->excludes(lookat)->excludes(distance)->excludes(azimuth)->excludes(elevation);
  cmd->add_option("--samples", v.multisamples,
                  "anti-aliasing samples (default: the model's; 0 renders ~2x faster)")
      ->check(CLI::Range(0, 16));
  cmd->add_option("--gl", v.gl, "OpenGL backend osmesa|egl (default: $MUJOCO_GL, else osmesa)");
  cmd->add_option("--layout", args->layout,
                  "scene | scene+hand: the hand close-up camera beside the scene and the ToF/phase "
                  "strip chart under both (--frames: depth and segmentation of the scene camera)")
      ->capture_default_str();
  cmd->add_option("--cell", args->cell,
                  "the trial `grid` runs for this cell, IX,IY (its offset and seed; the row is "
                  "printed)");
  cmd->add_option("--controller", args->controller, "with --cell: baseline | partial | full");
  cmd->add_flag("!--no-overlay", v.overlays, "no ToF rays, contact forces or text");
  cmd->add_flag("--force", args->force, "replace an existing --out file (never a study's)");
  cmd->callback([args, &exit_code] { exit_code = render(*args); });
}

}  // namespace rg::app
