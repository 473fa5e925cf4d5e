#include "results/video_cells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rg {

std::vector<VideoCell> choose_video_cells(const std::vector<TrialRecord>& rows, int k) {
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), 0);
  // failures first, nearest the nominal location first; then successes, farthest first
  auto key = [&](std::size_t i) {
    const double r = std::hypot(rows[i].dx_mm, rows[i].dy_mm);
    return rows[i].outcome == TrialOutcome::kSuccess ? 1e9 - r : r;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::vector<VideoCell> out;
  for (std::size_t i = 0; i < order.size() && static_cast<int>(out.size()) < k; ++i) {
    const TrialRecord& r = rows[order[i]];
    out.push_back({r.controller, r.ix, r.iy, r.outcome});
  }
  return out;
}

std::string video_file_name(const VideoCell& c) {
  return c.controller + "_ix" + std::to_string(c.ix) + "_iy" + std::to_string(c.iy) + ".mp4";
}

}  // namespace rg
