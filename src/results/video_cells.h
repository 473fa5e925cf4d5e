#pragma once
// Which trials of a finished grid study `grid --videos K` renders: the failures nearest the
// nominal location (smallest offset), the ones a person most wants to see; when fewer than K
// trials failed, the successes farthest out (the edge of the success area) fill the rest.

#include <string>
#include <vector>

#include "trial/trial_record.h"

namespace rg {

struct VideoCell {
  std::string controller;
  int ix = 0, iy = 0;
  TrialOutcome outcome = TrialOutcome::kSuccess;
};

// Deterministic: ties are broken by trials.csv's order. A sharded study (--shard) has only its
// own rows: the choice is among them.
std::vector<VideoCell> choose_video_cells(const std::vector<TrialRecord>& rows, int k);

// "<controller>_ix<IX>_iy<IY>.mp4", the file name of a chosen cell's video.
std::string video_file_name(const VideoCell& cell);

}  // namespace rg
