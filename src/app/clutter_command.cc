#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "scenario/scenario_loader.h"
#include "study/clutter_study.h"

namespace rg::app {

void add_clutter_command(CLI::App& app, int& exit_code) {
  struct Args {
    ScenarioArgs scenario;
    int attempts = -1;
    int jobs = 1;
    std::string out;
    bool quiet = false;
    std::string gl;
    std::string video;
    int video_attempts = -1;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "clutter", "clear a cluttered shelf with the RGB-D vision planner (Table II)");
  add_scenario_options(cmd, args->scenario, true);
  cmd->add_option("--attempts", args->attempts, "grasp attempts (default: clutter.attempts)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--jobs", args->jobs, "scenes simulated in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--out", args->out, "output directory (trials.csv, summary.json)")->required();
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->add_option("--gl", args->gl, "osmesa | egl (default: $MUJOCO_GL, else osmesa)");
  cmd->add_option("--video", args->video, "also render each attempt to DIR/attempt_S_A.mp4");
  cmd->add_option("--video-attempts", args->video_attempts,
                  "with --video: only the first K attempts of each scene (default: all)")
      ->check(CLI::Range(0, 100000));
  cmd->callback([args, &exit_code] {
    const Scenario s = load_scenario(args->scenario.scenario, args->scenario.overrides);
    ClutterStudyOptions o;
    o.scenario_name = args->scenario.scenario;
    o.attempts = args->attempts;
    o.jobs = args->jobs;
    o.out_dir = args->out;
    o.progress = !args->quiet;
    o.gl = args->gl;
    o.video_dir = args->video;
    o.video_attempts = args->video_attempts;
    const ClutterSummary summary = run_clutter_study(s, o);
    print_clutter_table(stdout, summary);
    std::printf("speed: %.1f s simulated in %.1f s wall\n", summary.simulated, summary.wall);
    if (summary.attempts == 0) {
      std::fprintf(stderr,
                   "clutter: no grasp attempt was made: the planner never got a detection "
                   "(clutter.miss_rate = %g); see the scene ends above\n",
                   s.clutter.miss_rate);
    }
    std::printf("wrote %s/{trials.csv,summary.json,scenario.yaml}\n", o.out_dir.c_str());
    exit_code = 0;
  });
}

}  // namespace rg::app
