#include "app/cell_videos.h"

#include <filesystem>

#include "render/controller_overlay.h"
#include "results/trial_csv.h"
#include "results/video_cells.h"
#include "sim/sim_backend.h"
#include "study/cell_replay.h"

namespace rg::app {

int render_cell_videos(const std::string& dir, int k, const VideoOptions& base, std::FILE* out) {
  namespace fs = std::filesystem;
  const std::vector<VideoCell> cells =
      choose_video_cells(read_trials_csv((fs::path(dir) / "trials.csv").string()), k);
  const fs::path videos = fs::path(dir) / "videos";
  fs::create_directories(videos);
  int differing = 0;
  for (const VideoCell& c : cells) {
    const CellReplay replay =
        prepare_cell_replay(dir, std::to_string(c.ix) + "," + std::to_string(c.iy), c.controller);
    VideoOptions o = base;
    o.out = (videos / video_file_name(c)).string();
    o.tof_max_range = replay.scenario.sensors.tof_max_range;
    GraspStatus live;
    VideoRecorder recorder(o, overlay_from(live));
    const TrialResult r = run_grasp(
        replay.scenario, replay.spec, nullptr, [&](SimBackend& b) { recorder.attach(b); }, &live);
    recorder.finish();
    const bool same = replay.recorded && format_trial_row(*replay.recorded) ==
                                             format_trial_row(replayed_record(replay, r));
    differing += same ? 0 : 1;
    std::fprintf(out, "wrote %s: %s, ix %d, iy %d: %s; %s\n", o.out.c_str(), c.controller.c_str(),
                 c.ix, c.iy, to_string(r.record.outcome),
                 same ? "the row of trials.csv" : "DIFFERS from trials.csv (a bug)");
  }
  return differing;
}

}  // namespace rg::app
