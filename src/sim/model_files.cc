#include "sim/model_files.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/input_file.h"
#include "sim/data_paths.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxFiles = 500;  // far below mjMAXVFS; the platform reads 8

std::string display_path(const std::string& resolved) {
  const fs::path root = fs::path(data_root()).lexically_normal();
  const fs::path rel = fs::path(resolved).lexically_relative(root);
  if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  return resolved;
}

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof(out), "%016llx", static_cast<unsigned long long>(h));
  return out;
}

// The five predefined XML entities (all MJCF writers use); others are kept as written.
std::string xml_unescape(const std::string& v) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    bool done = false;
    for (const auto& [name, c] : kEntities) {
      if (v.compare(i, std::strlen(name), name) == 0) {
        out += c;
        i += std::strlen(name) - 1;
        done = true;
        break;
      }
    }
    if (!done) out += v[i];
  }
  return out;
}

struct FileAttribute {
  std::string element;
  std::size_t begin = 0, end = 0;  // the value's bytes in the text
};

// Every `file` attribute of an element, outside comments, CDATA and declarations. A malformed
// document ends the scan; MuJoCo then reports it with its line.
std::vector<FileAttribute> file_attributes(const std::string& t) {
  std::vector<FileAttribute> out;
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t i = 0;
  while ((i = t.find('<', i)) != std::string::npos) {
    auto skip_to = [&](const char* end) {
      const std::size_t at = t.find(end, i);
      i = at == std::string::npos ? t.size() : at + std::strlen(end);
    };
    if (t.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (t.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (t.compare(i, 2, "<?") == 0 || t.compare(i, 2, "<!") == 0 ||
               t.compare(i, 2, "</") == 0) {
      skip_to(">");
    } else {
      std::size_t j = i + 1;
      while (j < t.size() && !is_space(t[j]) && t[j] != '>' && t[j] != '/') ++j;
      const std::string element = t.substr(i + 1, j - i - 1);
      while (true) {  // attributes: name = "value" | 'value'
        while (j < t.size() && is_space(t[j])) ++j;
        if (j >= t.size()) return out;
        if (t[j] == '>' || t[j] == '/') break;
        const std::size_t name_begin = j;
        while (j < t.size() && !is_space(t[j]) && t[j] != '=' && t[j] != '>') ++j;
        const std::string name = t.substr(name_begin, j - name_begin);
        while (j < t.size() && is_space(t[j])) ++j;
        if (j >= t.size() || t[j] != '=') return out;
        ++j;
        while (j < t.size() && is_space(t[j])) ++j;
        if (j >= t.size() || (t[j] != '"' && t[j] != '\'')) return out;
        const std::size_t close = t.find(t[j], j + 1);
        if (close == std::string::npos) return out;
        if (name == "file") out.push_back({element, j + 1, close});
        j = close + 1;
      }
      i = j;
    }
  }
  return out;
}

}  // namespace

std::string resolve_model_path(const std::string& path, const std::string& key) {
  const std::string shown = printable(path, 200);
  if (path.empty()) throw ConfigError(key + ": empty path; fix: give a model file");
  const fs::path p(path);
  const fs::path resolved = (p.is_absolute() ? p : fs::path(data_root()) / p).lexically_normal();
  std::error_code ec;
  if (fs::exists(resolved, ec)) return resolved.string();
  if (!p.is_absolute() && fs::exists(p, ec)) {
    throw ConfigError(key + ": file not found: '" + shown + "' under the data root " + data_root() +
                      " (a relative model path resolves only there; the current directory's " +
                      "file is not used); fix: give its absolute path, e.g. " +
                      printable(fs::absolute(p).lexically_normal().string(), 200));
  }
  throw ConfigError(key + ": file not found: '" + shown + "' (" +
                    (p.is_absolute() ? std::string("no such file")
                                     : "looked for " + printable(resolved.string(), 200)) +
                    "); fix: give a path relative to the data root " + data_root() +
                    " or an absolute one (set RG_DATA_DIR to move the root)");
}

std::string ModelFileSet::next_name(const std::string& resolved) {
  // only safe characters: the name is spliced into an include attribute
  std::string base = fs::path(resolved).filename().string();
  for (char& c : base) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  }
  if (base.size() > 200) base = base.substr(base.size() - 200);
  std::string name = "f";  // (appended piecewise: GCC 12 warns falsely on a + chain here)
  name += std::to_string(texts_.size());
  name += '_';
  name += base;
  return name;
}

std::string ModelFileSet::add(const std::string& resolved, const std::string& key) {
  return add_file(resolved, key, false);
}

std::string ModelFileSet::add_copy(const std::string& resolved, const std::string& key) {
  return add_file(resolved, key, true);
}

void ModelFileSet::add_text(const std::string& name, const std::string& text) {
  texts_.push_back({name, text});
}

std::string ModelFileSet::add_file(const std::string& resolved, const std::string& key, bool copy) {
  const std::string shown = display_path(resolved);
  const bool first_read = check_can_add(resolved, shown, key, copy);
  std::string text = read_input_file(resolved, key);
  total_bytes_ += text.size();
  if (total_bytes_ > kMaxInputBytes) {
    throw ConfigError(key + ": " + printable(shown, 200) +
                      ": the model's files exceed 16 MiB together; fix: a smaller model");
  }
  const std::string name = next_name(resolved);
  if (first_read) {
    read_.push_back(resolved);
    entries_.push_back({shown, text.size(), fnv1a64(text)});
  }
  shown_.emplace_back(name, shown);
  const std::size_t slot = texts_.size();
  texts_.push_back({name, ""});  // the slot keeps the order files were first read in
  stack_.push_back(resolved);
  std::string rewritten = with_includes_added(resolved, shown, text);
  stack_.pop_back();
  texts_[slot].text = std::move(rewritten);
  return name;
}

bool ModelFileSet::check_can_add(const std::string& resolved, const std::string& shown,
                                 const std::string& key, bool copy) const {
  if (std::find(stack_.begin(), stack_.end(), resolved) != stack_.end()) {
    std::string chain;
    for (const auto& s : stack_) chain += display_path(s) + " -> ";
    throw ConfigError(key + ": " + printable(shown, 200) + " includes itself (" +
                      printable(chain + shown, 300) + "); fix: remove the include");
  }
  const bool seen = std::find(read_.begin(), read_.end(), resolved) != read_.end();
  if (seen && !copy) {
    throw ConfigError(key + ": " + printable(shown, 200) +
                      " is included a second time (MuJoCo 2.2.2 includes a file once per " +
                      "model); fix: include it once");
  }
  if (texts_.size() >= kMaxFiles) {
    throw ConfigError(key + ": the model reads more than 500 files; fix: fewer includes");
  }
  return !seen;
}

std::string ModelFileSet::with_includes_added(const std::string& resolved, const std::string& shown,
                                              const std::string& text) {
  // includes resolve against this file's directory; their values become VFS names
  const fs::path dir = fs::path(resolved).parent_path();
  std::string rewritten;
  std::size_t copied = 0;
  for (const FileAttribute& a : file_attributes(text)) {
    const std::string value = xml_unescape(text.substr(a.begin, a.end - a.begin));
    const std::string where = printable(shown, 200) + ": <" + printable(a.element, 40) +
                              " file=\"" + printable(value, 200) + "\">";
    if (a.element != "include") {
      throw ConfigError(where +
                        ": a model here reads no mesh, texture, height field or skin files; fix: "
                        "use primitive geoms and builtin textures (models/README.md)");
    }
    if (value.empty()) throw ConfigError(where + ": empty include; fix: name a file");
    const fs::path target =
        (fs::path(value).is_absolute() ? fs::path(value) : dir / value).lexically_normal();
    std::error_code ec;
    if (!fs::exists(target, ec)) {
      throw ConfigError(where + ": no file " + printable(target.string(), 200) +
                        " (an include resolves against the directory of the file that " +
                        "contains it); fix: correct the path");
    }
    const std::string included = add_file(target.string(), where, false);
    rewritten.append(text, copied, a.begin - copied);
    rewritten += included;
    copied = a.end;
  }
  rewritten.append(text, copied, std::string::npos);
  return rewritten;
}

std::string ModelFileSet::with_paths(const std::string& text) const {
  // one pass, longest name first at each position: a path put in is never replaced again
  std::vector<std::pair<std::string, std::string>> names = shown_;
  std::sort(names.begin(), names.end(),
            [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    for (const auto& [vfs_name, shown] : names) {
      if (text.compare(i, vfs_name.size(), vfs_name) == 0) {
        out += shown;
        i += vfs_name.size();
        replaced = true;
        break;
      }
    }
    if (!replaced) out += text[i++];
  }
  return out;
}

void ModelFileSet::fill_vfs(mjVFS* vfs) const {
  for (const Text& t : texts_) {
    const int r = mj_makeEmptyFileVFS(vfs, t.vfs_name.c_str(), static_cast<int>(t.text.size()));
    if (r != 0) {
      throw ConfigError(
          t.vfs_name + ": the model has too many files for MuJoCo's VFS; fix: " + "fewer includes");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs, t.vfs_name.c_str())], t.text.data(),
                t.text.size());
  }
}

}  // namespace rg
