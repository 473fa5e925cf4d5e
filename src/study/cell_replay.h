#pragma once
// `reflexgrasp run --from DIR --cell IX,IY --controller NAME`: one trial of a grid study run again
// exactly as the study ran it: DIR/scenario.yaml (the study's effective scenario), the cell's
// offset and the study's seed for it (trial_seed), so the row it gives must equal the one in
// DIR/trials.csv (the physics is deterministic).

#include <optional>
#include <string>
#include <utility>

#include "scenario/scenario.h"
#include "study/grid_study.h"
#include "trial/grasp_run.h"
#include "trial/trial_record.h"

namespace rg {

struct CellReplay {
  std::string scenario_path;  // DIR/scenario.yaml
  Scenario scenario;
  GridCellSpec cell;
  GraspRunSpec spec;                    // the controller, the cell's offset, its trial seed
  std::optional<TrialRecord> recorded;  // DIR/trials.csv's row of (controller, cell), when there
};

// "IX,IY" -> (IX, IY); throws ConfigError naming --cell.
std::pair<int, int> parse_cell(const std::string& text);

// Throws ConfigError (one line, naming DIR, --cell or --controller and the fix) when DIR is not a
// study directory, the cell is not in the study's grid or the controller is unknown.
CellReplay prepare_cell_replay(const std::string& dir, const std::string& cell,
                               const std::string& controller);

// One cell of the study `grid --scenario PATH` would run on `scenario` (no recorded row): what
// `view --scenario FILE --cell IX,IY --controller NAME` shows. Throws ConfigError as above.
CellReplay prepare_scenario_cell(const Scenario& scenario, const std::string& path,
                                 const std::string& cell, const std::string& controller);

// The trial's row as the study writes it (the cell's indices filled in).
TrialRecord replayed_record(const CellReplay& replay, const TrialResult& result);

}  // namespace rg
