#pragma once
// The "model_files" list of a results directory's summary.json: which files the model read
// (sim/model_files.h), so a result names the model that ran, and merge can tell shards apart
// that ran on different copies.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/model_files.h"

namespace rg {

// [{"path": ..., "bytes": ..., "fnv1a64": ...}, ...] in the order read.
nlohmann::ordered_json model_files_to_json(const std::vector<ModelFileEntry>& files);
// The inverse; a missing key is an empty list (a summary written before the list existed).
// Throws ConfigError naming `file` for a list of the wrong shape.
std::vector<ModelFileEntry> model_files_from_json(const nlohmann::json& summary,
                                                  const std::string& file);

}  // namespace rg
