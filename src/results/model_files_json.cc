#include "results/model_files_json.h"

#include "core/error.h"

namespace rg {

nlohmann::ordered_json model_files_to_json(const std::vector<ModelFileEntry>& files) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const ModelFileEntry& f : files) {
    out.push_back({{"path", f.path}, {"bytes", f.bytes}, {"fnv1a64", f.fnv1a64}});
  }
  return out;
}

std::vector<ModelFileEntry> model_files_from_json(const nlohmann::json& summary,
                                                  const std::string& file) {
  std::vector<ModelFileEntry> out;
  if (!summary.is_object() || !summary.contains("model_files")) return out;
  const nlohmann::json& list = summary["model_files"];
  const auto bad = [&] {
    return ConfigError(file +
                       ": \"model_files\" is not a list of {path, bytes, fnv1a64}; fix: re-run "
                       "that study");
  };
  if (!list.is_array()) throw bad();
  for (const auto& e : list) {
    if (!e.is_object() || !e.contains("path") || !e["path"].is_string() || !e.contains("bytes") ||
        !e["bytes"].is_number_unsigned() || !e.contains("fnv1a64") || !e["fnv1a64"].is_string()) {
      throw bad();
    }
    out.push_back({e["path"].get<std::string>(), e["bytes"].get<std::size_t>(),
                   e["fnv1a64"].get<std::string>()});
  }
  return out;
}

}  // namespace rg
