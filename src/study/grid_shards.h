#pragma once
// A grid study split over machines (grid --shard K/N) and joined again (merge).

#include <string>
#include <utility>
#include <vector>

#include "results/study_summary.h"

namespace rg {

// "K/N" -> (K, N); throws ConfigError naming --shard.
std::pair<int, int> parse_shard(const std::string& text);

// Joins the directories of a sharded study (same scenario.yaml in each) into `out_dir`: the
// trials.csv, summary.json and figure a single run of the whole study writes, byte for byte.
// Throws ConfigError when the shards disagree, overlap, or leave trials out.
StudySummary merge_grid_studies(const std::vector<std::string>& shard_dirs,
                                const std::string& out_dir);

}  // namespace rg
