// reflexgrasp render: a video (and optionally PNG frames) of one run of a scenario.

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "experiment/grasp_run.h"
#include "render/controller_overlay.h"
#include "render/video_recorder.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_backend.h"

namespace rg::app {
namespace {

struct RenderArgs {
  ScenarioArgs scenario;
  VideoOptions video;
  std::vector<double> lookat;
};

int render(RenderArgs& args) {
  const Scenario s = load_scenario(args.scenario.scenario, args.scenario.overrides);
  if (!args.lookat.empty()) {
    for (int i = 0; i < 3; ++i) args.video.view.lookat[i] = args.lookat[i];
  }
  args.video.tof_max_range = s.sensors.tof_max_range;
  // the GL context and the options are checked before the run starts
  GraspStatus live;
  VideoRecorder recorder(args.video, overlay_from(live));
  const TrialResult r = run_grasp(
      s, nullptr, [&](SimBackend& b) { recorder.attach(b); }, &live);
  recorder.finish();
  const VideoOptions& v = args.video;
  std::printf("wrote %s: %d frames, %dx%d at %g fps, %gx slow motion, %.2f s simulated; ",
              v.out.c_str(), recorder.frames(), v.width, v.height, v.fps, v.slowmo, r.simulated);
  print_grasp_outcome(stdout, r);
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
  cmd->add_option("--width", v.width, "video width [px]")->capture_default_str();
  cmd->add_option("--height", v.height, "video height [px]")->capture_default_str();
  cmd->add_option("--fps", v.fps, "video frame rate")->capture_default_str();
  cmd->add_option("--slowmo", v.slowmo, "slow-motion factor K (1 = real time)")
      ->capture_default_str();
  auto* camera = cmd->add_option("--camera", v.view.camera, "a camera of the model, by name");
  auto* lookat = cmd->add_option("--lookat", args->lookat, "free camera target x,y,z [m]")
                     ->expected(3)
                     ->delimiter(',');
  auto* distance = cmd->add_option("--distance", v.view.distance, "free camera distance [m]")
                       ->capture_default_str();
  auto* azimuth = cmd->add_option("--azimuth", v.view.azimuth, "free camera azimuth [deg]")
                      ->capture_default_str();
  auto* elevation = cmd->add_option("--elevation", v.view.elevation, "free camera elevation [deg]")
                        ->capture_default_str();
  camera->excludes(lookat)->excludes(distance)->excludes(azimuth)->excludes(elevation);
  cmd->add_option("--samples", v.multisamples,
                  "anti-aliasing samples (default: the model's; 0 renders ~2x faster)")
      ->check(CLI::Range(0, 16));
  cmd->add_option("--gl", v.gl, "OpenGL backend osmesa|egl (default: $MUJOCO_GL, else osmesa)");
  cmd->add_flag("!--no-overlay", v.overlays, "no ToF rays, contact forces or text");
  cmd->callback([args, &exit_code] { exit_code = render(*args); });
}

}  // namespace rg::app
