#pragma once
// `grid --videos K`: after a study, videos of K chosen trials (results/video_cells.h) in
// DIR/videos/, each the trial replayed from DIR exactly as `run --from` replays it, in the
// scene+hand layout.

#include <cstdio>
#include <string>

#include "render/video_recorder.h"

namespace rg::app {

// Returns the number of replays whose row differed from trials.csv (0: every video shows the
// study's own trial). `base`: size, rate and layout; its `out` is set per video.
int render_cell_videos(const std::string& dir, int k, const VideoOptions& base, std::FILE* out);

}  // namespace rg::app
