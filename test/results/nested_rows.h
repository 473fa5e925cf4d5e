#pragma once
// A grid study's rows made by hand, for the tests of what is computed from rows (summary,
// verdict, figures): every cell for each controller.

#include <algorithm>
#include <utility>
#include <vector>

#include "results/study_summary.h"

namespace rg::testing {

// every cell for each controller; the n cells nearest the nominal location succeed, so the sets
// are nested discs well inside the 21 x 21 grid.
inline std::vector<TrialRecord> nested_rows(const StudyInfo& info, int n_base, int n_partial,
                                            int n_full) {
  std::vector<std::pair<int, int>> order;
  for (int ix = info.ix_min; ix <= info.ix_max; ++ix) {
    for (int iy = info.iy_min; iy <= info.iy_max; ++iy) order.emplace_back(ix, iy);
  }
  std::stable_sort(order.begin(), order.end(), [](auto a, auto b) {
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  std::vector<TrialRecord> rows;
  const std::pair<const char*, int> sets[] = {
      {"baseline", n_base}, {"partial", n_partial}, {"full", n_full}};
  for (const auto& [name, n] : sets) {
    for (std::size_t k = 0; k < order.size(); ++k) {
      TrialRecord r;
      r.controller = name;
      r.ix = order[k].first;
      r.iy = order[k].second;
      r.cell = (r.ix - info.ix_min) * (info.iy_max - info.iy_min + 1) + (r.iy - info.iy_min);
      r.dx_mm = r.ix * info.step_mm;
      r.dy_mm = r.iy * info.step_mm;
      r.success = static_cast<int>(k) < n;
      r.outcome = r.success ? TrialOutcome::kSuccess : TrialOutcome::kMissed;
      if (!r.success && k % 3 == 0) r.outcome = TrialOutcome::kKnockedOver;
      r.time_to_grasp = r.success ? 1.0 + 0.001 * static_cast<double>(k) : -1.0;
      r.trial_time = 5.0;
      r.regrasps = static_cast<int>(k % 3);
      r.peak_force = 1.0 + 0.1 * static_cast<double>(k % 17);
      rows.push_back(r);
    }
  }
  return rows;
}

}  // namespace rg::testing
