#pragma once
// The adaptive grid sweep (`grid --adaptive`): a controller's success set grown outwards from
// the nominal cell instead of every cell run. The nominal cell and its 8 neighbours are run
// first; then every cell 8-adjacent to a success that has not been run, wave after wave, until
// no success has an unrun neighbour: each set found is closed by a ring of failures (or the
// grid's border). Trials are deterministic per cell (trial_seed), so every cell it runs has the
// row the exhaustive sweep gives it, and the areas agree exactly unless a set has an island: a
// success not 8-connected to the nominal cell's set, which this sweep never sees
// (`scripts/adaptive-check.sh` compares both sweeps and lists such islands).

#include <cstddef>
#include <vector>

#include "study/grid_study.h"

namespace rg {

class AdaptiveFlood {
 public:
  explicit AdaptiveFlood(const GridCells& cells);
  // The cells (indices into `cells`) to run next, in ascending order; empty once closed.
  std::vector<std::size_t> next_wave();
  // The outcome of a cell of the last wave.
  void record(std::size_t cell, bool success);
  std::size_t evaluated() const { return evaluated_; }
  int waves() const { return waves_; }

 private:
  void queue(int ix, int iy);

  const GridCells& cells_;
  std::vector<char> state_;  // per cell: 0 unseen, 1 queued, 2 run
  std::vector<std::size_t> queued_;
  std::size_t evaluated_ = 0;
  int waves_ = 0;
};

}  // namespace rg
