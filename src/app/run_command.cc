#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "experiment/grasp_run.h"
#include "hw/can_run.h"
#include "render/controller_overlay.h"
#include "render/video_recorder.h"
#include "scenario/scenario_loader.h"

namespace rg::app {

namespace {

int run_single(const ScenarioArgs& args, const std::string& backend, const std::string& video,
               const hw::CanRunOptions& can) {
  const Scenario s = load_scenario(args.scenario, args.overrides);
  if (backend == "can") return hw::run_on_can(s, can, stdout);
  // --video: the render command's defaults (1280x720, 30 fps, free camera); the overlay shows
  // the controller's phase and which potential fields act
  GraspStatus live;
  std::unique_ptr<VideoRecorder> recorder;
  if (!video.empty()) {
    VideoOptions options;
    options.out = video;
    options.tof_max_range = s.sensors.tof_max_range;
    recorder = std::make_unique<VideoRecorder>(options, overlay_from(live));
  }
  const TrialResult r = run_grasp(
      s, stdout,
      [&](SimBackend& b) {
        if (recorder) recorder->attach(b);
      },
      &live);
  if (recorder) recorder->finish();
  std::printf("\n");
  print_grasp_outcome(stdout, r);
  return r.record.outcome == TrialOutcome::kSimFault ? 1 : 0;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    std::string backend = "sim";
    std::string video;
    hw::CanRunOptions can;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("run", "one run of a scenario, printed as it goes");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--backend", args->backend, "sim | can")->check(CLI::IsMember({"sim", "can"}));
  cmd->add_option("--video", args->video, "also write an H.264 MP4 of the run (see `render`)");
  cmd->add_option("--transport", args->can.transport,
                  "--backend=can: udp:HOST:PORT of the emulator");
  cmd->add_option("--iface", args->can.iface, "--backend=can: SocketCAN interface, e.g. can0");
  cmd->add_option("--realtime", args->can.realtime, "--backend=can: mlockall + SCHED_FIFO")
      ->check(CLI::IsMember({"enforce", "ignore"}));
  cmd->add_option("--watchdog-ms", args->can.watchdog_ms, "--backend=can: reply timeout [ms]");
  cmd->callback([args, &exit_code] {
    exit_code = run_single(args->scenario, args->backend, args->video, args->can);
  });
}

}  // namespace rg::app
