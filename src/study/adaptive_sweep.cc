#include "study/adaptive_sweep.h"

#include <algorithm>

namespace rg {

AdaptiveFlood::AdaptiveFlood(const GridCells& cells) : cells_(cells), state_(cells.size(), 0) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) queue(dx, dy);
  }
}

void AdaptiveFlood::queue(int ix, int iy) {
  GridCellSpec c;
  if (!cells_.find(ix, iy, &c)) return;  // beyond the border: the border closes the set
  const auto i = static_cast<std::size_t>(c.cell);
  if (state_[i] != 0) return;
  state_[i] = 1;
  queued_.push_back(i);
}

std::vector<std::size_t> AdaptiveFlood::next_wave() {
  std::vector<std::size_t> wave;
  wave.swap(queued_);
  std::sort(wave.begin(), wave.end());
  for (std::size_t i : wave) state_[i] = 2;
  evaluated_ += wave.size();
  if (!wave.empty()) ++waves_;
  return wave;
}

void AdaptiveFlood::record(std::size_t cell, bool success) {
  if (!success) return;
  const GridCellSpec c = cells_.at(cell);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) queue(c.ix + dx, c.iy + dy);
  }
}

}  // namespace rg
