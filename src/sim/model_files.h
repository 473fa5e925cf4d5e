#pragma once
// The one rule for every file a model reads (docs/cli.md "Model files"):
//  - a model path a user gives (model.scene, info --model) is absolute, or relative to the data
//    root (the repository, or $RG_DATA_DIR); the current directory is never searched, so a
//    same-named file there can neither win over nor lose to the repository's copy;
//  - an <include file="..."> resolves against the directory of the file that contains it
//    (an absolute include as is), at any depth, whatever the file's name;
//  - an object kind is data root/models/objects/<kind>.xml.
// MuJoCo 2.2.2 itself resolves every include against the root file's directory and finds VFS
// files by base name only, so same-named files collide; this set gives every file it reads a
// unique VFS name and rewrites the includes to those names, so MuJoCo sees exactly these files.

#include <mujoco/mujoco.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rg {

// `path` per the rule above, as an absolute normal path; throws ConfigError naming `key` and
// the fix when no such file exists (and says so when only the current directory has one).
std::string resolve_model_path(const std::string& path, const std::string& key);

// A file a model read, for `info` and the results (summary.json "model_files").
struct ModelFileEntry {
  std::string path;  // relative to the data root when inside it, else absolute
  std::size_t bytes = 0;
  std::string fnv1a64;  // of the bytes: tells two machines' copies apart
};

class ModelFileSet {
 public:
  // Reads the file at `resolved` (a resolve_model_path result) and, recursively, every file it
  // includes; returns the VFS name to include it by. Throws ConfigError (naming `key` or the
  // including file, and the fix) for a missing, unreadable, cyclic or twice-included file, or a
  // file attribute other than <include>'s (meshes, textures: the models are primitives only).
  std::string add(const std::string& resolved, const std::string& key);
  // Another copy of a file (MuJoCo 2.2.2 includes a file once per model): one more VFS name.
  std::string add_copy(const std::string& resolved, const std::string& key);
  // Adds generated MJCF under `name` (a name no file here has).
  void add_text(const std::string& name, const std::string& text);

  // Every file read, each once, in the order first read.
  const std::vector<ModelFileEntry>& files() const { return entries_; }
  // `text` (a MuJoCo error) with every VFS name replaced by the path of the file it holds.
  std::string with_paths(const std::string& text) const;
  // Copies every text into `vfs` (made by mj_defaultVFS); throws ConfigError when it is full.
  void fill_vfs(mjVFS* vfs) const;

 private:
  struct Text {
    std::string vfs_name, text;
  };
  std::string add_file(const std::string& resolved, const std::string& key, bool copy);
  // add_file's stages: refuses an include loop, a second include and too many files (true when
  // the file was not read before); the text with each include replaced by its VFS name
  bool check_can_add(const std::string& resolved, const std::string& shown, const std::string& key,
                     bool copy) const;
  std::string with_includes_added(const std::string& resolved, const std::string& shown,
                                  const std::string& text);
  std::string next_name(const std::string& resolved);

  std::vector<Text> texts_;
  std::vector<ModelFileEntry> entries_;
  std::vector<std::string> read_;                           // resolved paths read
  std::vector<std::pair<std::string, std::string>> shown_;  // (VFS name, path shown), copies too
  std::vector<std::string> stack_;  // the include chain being read (cycle check)
  std::size_t total_bytes_ = 0;
};

}  // namespace rg
