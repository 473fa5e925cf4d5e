// The one rule for the files a model reads (sim/model_files.h): relative model paths resolve
// against the data root only, includes against the including file's directory, and a file is
// read for what it is, whatever its name; the set lists what was read.

#include "sim/model_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/error.h"
#include "sim/data_paths.h"
#include "sim/scene_builder.h"
#include "support/cli_runner.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

using rg::testing::empty_dir;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A scene of the user's: the repo's platform by absolute path, plus a marker body.
std::string user_scene(const std::string& marker, const std::string& extra_include = "") {
  return "<mujoco>\n  <include file=\"" + data_root() + "/models/platform.xml\"/>\n" +
         extra_include + "  <worldbody>\n    <body name=\"" + marker +
         "\" pos=\"2 2 0\"><geom type=\"sphere\" size=\"0.01\"/></body>\n  </worldbody>\n"
         "</mujoco>\n";
}

TEST(ModelFiles, AUserSceneNamedLikeARepoFileIsTheUsersFile) {
  const fs::path d = empty_dir("dir");
  // cup.xml and platform.xml are repo files' names: before, the repo's copies were loaded
  write(d / "cup.xml", user_scene("users_cup_scene"));
  std::vector<ModelFileEntry> files;
  const ModelPtr m =
      build_model((d / "cup.xml").string(), {{"object", "cup"}}, 0.001, "", 0.0, &files);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "users_cup_scene"), 0);
  ASSERT_GE(files.size(), 6u);
  EXPECT_EQ(files[0].path, (d / "cup.xml").string());  // outside the data root: absolute
  EXPECT_EQ(files[1].path, "models/platform.xml");
  EXPECT_EQ(files.back().path, "models/objects/cup.xml");  // the object, the repo's
  for (const auto& f : files) EXPECT_EQ(f.fnv1a64.size(), 16u) << f.path;
}

TEST(ModelFiles, IncludesResolveAgainstTheIncludingFilesDirectory) {
  const fs::path d = empty_dir("dir");
  // scene.xml includes sub/part.xml, which includes more.xml: sub/more.xml, not d/more.xml
  write(d / "scene.xml", user_scene("marker", "  <include file=\"sub/part.xml\"/>\n"));
  write(d / "sub" / "part.xml", "<mujoco><include file=\"more.xml\"/></mujoco>\n");
  write(d / "sub" / "more.xml",
        "<mujoco><worldbody><body name=\"from_sub\" pos=\"3 3 0\"><geom type=\"sphere\" "
        "size=\"0.01\"/></body></worldbody></mujoco>\n");
  write(d / "more.xml", "<mujoco><worldbody><body name=\"decoy\"/></worldbody></mujoco>\n");
  std::vector<ModelFileEntry> files;
  const ModelPtr m = build_model((d / "scene.xml").string(), {}, 0.001, "", 0.0, &files);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "from_sub"), 0);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, "decoy"), 0);
  bool listed = false;
  for (const auto& f : files) listed = listed || f.path == (d / "sub" / "more.xml").string();
  EXPECT_TRUE(listed);
}

TEST(ModelFiles, TheCurrentDirectoryNeverWinsNorIsSilentlyIgnored) {
  const fs::path d = empty_dir("dir");
  write(d / "models" / "scenes" / "table.xml", "<mujoco><worldbody/></mujoco>\n");  // a decoy
  write(d / "only_here.xml", user_scene("only_here"));
  const fs::path before = fs::current_path();
  ASSERT_EQ(::chdir(d.c_str()), 0);
  std::vector<ModelFileEntry> files;
  const std::string repo_table = data_root() + "/models/scenes/table.xml";
  EXPECT_NO_THROW(build_model("models/scenes/table.xml", {}, 0.001, "", 0.0, &files));
  const std::string only_here = message_of([] { build_model("only_here.xml", {}, 0.001); });
  ASSERT_EQ(::chdir(before.c_str()), 0);
  ASSERT_FALSE(files.empty());
  EXPECT_EQ(files[0].path, "models/scenes/table.xml");
  EXPECT_EQ(files[0].bytes, fs::file_size(repo_table));
  // a file only the current directory has: refused, and the message says why and the fix
  EXPECT_NE(only_here.find("model.scene: file not found: 'only_here.xml' under the data root"),
            std::string::npos)
      << only_here;
  EXPECT_NE(only_here.find("give its absolute path, e.g. " + (d / "only_here.xml").string()),
            std::string::npos)
      << only_here;
}

TEST(ModelFiles, BadIncludesAreOneLineConfigErrors) {
  const fs::path d = empty_dir("dir");
  write(d / "missing.xml", "<mujoco><include file=\"platform.xml\"/></mujoco>\n");
  write(d / "loop.xml", "<mujoco><include file=\"./loop.xml\"/></mujoco>\n");
  write(d / "twice.xml",
        "<mujoco><include file=\"part.xml\"/><include file=\"part.xml\"/></mujoco>\n");
  write(d / "part.xml", "<mujoco/>\n");
  write(d / "mesh.xml", "<mujoco><asset><mesh name=\"m\" file=\"m.stl\"/></asset></mujoco>\n");
  // includes inside comments are not includes
  write(d / "commented.xml",
        "<mujoco><!-- <include file=\"nope.xml\"/> --><include file='part.xml'/></mujoco>\n");
  struct Case {
    const char* file;
    const char* needle;
  };
  for (const Case& c : {Case{"missing.xml", "<include file=\"platform.xml\">: no file"},
                        Case{"loop.xml", "includes itself"},
                        Case{"twice.xml", "part.xml is included a second time"},
                        Case{"mesh.xml", "<mesh file=\"m.stl\">"}}) {
    const std::string m = message_of([&] {
      ModelFileSet set;
      set.add(resolve_model_path((d / c.file).string(), "model.scene"), "model.scene");
    });
    EXPECT_NE(m.find(c.needle), std::string::npos) << c.file << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  ModelFileSet set;
  EXPECT_NO_THROW(set.add((d / "commented.xml").string(), "model.scene"));
  EXPECT_EQ(set.files().size(), 2u);
}

TEST(ModelFiles, InfoPrintsTheFilesTheModelRead) {
  const rg::testing::CliResult r = rg::testing::run_cli("info");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* f : {"model files (data root", "models/scenes/table.xml", "models/platform.xml",
                        "models/arm.xml", "models/gripper.xml", "models/gripper_drive.xml",
                        "models/objects/cup.xml"}) {
    EXPECT_NE(r.out.find(f), std::string::npos) << f << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("models/scenes/arm.xml"), std::string::npos);  // MuJoCo's stubs: unread
}

}  // namespace
}  // namespace rg
