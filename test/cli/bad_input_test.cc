// README "Bad input", one case per class of issue 14: each bad input is refused with exit code 2
// and exactly one stderr line naming the input, and the case's directory (the results
// directories and every file given to the command) is byte-identical before and after.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "support/cli_runner.h"
#include "support/file_text.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::CliResult;
using rg::testing::line_count;
using rg::testing::run_cli;
using rg::testing::slurp;

const std::string kSource = RG_SOURCE_DIR;
const std::string kGrid = kSource + "/scenarios/grid_cup.yaml";
const std::string kTable = kSource + "/scenarios/table_cup.yaml";
const std::string kClutter = kSource + "/scenarios/clutter_shelf.yaml";
// two cells (ix -1 and 0, iy 0) of the full controller: a study of two quick trials
const std::string kCells =
    " --set grid.step=0.05 --set 'grid.x_range=[-0.05,0.0]' --set 'grid.y_range=[0.0,0.0]' "
    "--quiet";
const std::string kTiny = kCells + " --controllers full";

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

// Every entry under dir: its kind and bytes (a link's target, not followed).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::none);
       it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    const std::string rel = p.lexically_relative(dir).string();  // follows no link
    const fs::file_status st = fs::symlink_status(p);
    if (fs::is_symlink(st)) {
      out[rel] = "link:" + fs::read_symlink(p).string();
    } else if (fs::is_regular_file(st)) {
      out[rel] = "file:" + slurp(p.string());
    } else if (fs::is_directory(st)) {
      out[rel] = "dir";
    } else {
      out[rel] = "other";
    }
  }
  return out;
}

struct Case {
  const char* klass;  // issue 14's class
  const char* what;
  // prepares files under `dir` (the study shards are in `study`) and returns the arguments
  std::function<std::string(const fs::path& dir, const fs::path& study)> setup;
  std::string needle;  // the input the message must name
};

std::string replace_first(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A copy of the finished two-trial study in dir/results.
fs::path copy_study(const fs::path& dir, const fs::path& study) {
  fs::copy(study / "whole", dir / "results", fs::copy_options::recursive);
  return dir / "results";
}

std::string grid_resume(const fs::path& dir) {
  return "grid --scenario " + kGrid + kTiny + " --out " + (dir / "results").string();
}

std::vector<Case> cases() {
  return {
      // 5: results directories a bad run could damage
      {"5", "duplicate controllers",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kCells + " --controllers full,full --out " +
                (d / "results").string();
       },
       "--controllers"},
      {"5", "set-up failure (unreachable home) claims nothing",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny +
                " --set task.start_at_pregrasp=false --set 'arm.home_palm=[3,3,3]' --out " +
                (d / "results").string();
       },
       "arm.home_palm"},
      {"5", "set-up failure (unreachable pre-grasp) claims nothing",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --set 'task.target_xy=[1.5,0]' --out " +
                (d / "results").string();
       },
       "pre-grasp"},
      {"5", "broken model claims nothing",
       [](const fs::path& d, const fs::path&) {
         write(d / "broken.xml", "<mujoco><worldbody><geom type=\"nope\"/></worldbody></mujoco>\n");
         return "grid --scenario " + kGrid + kTiny +
                " --set model.scene=" + (d / "broken.xml").string() + " --out " +
                (d / "results").string();
       },
       "broken.xml"},
      {"5", "trials without scenario.yaml",
       [](const fs::path& d, const fs::path& s) {
         fs::remove(copy_study(d, s) / "scenario.yaml");
         return grid_resume(d);
       },
       "trials.csv"},
      {"5", "duplicated row with a trial missing",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         const std::string csv = slurp((r / "trials.csv").string());
         const auto second = csv.find("\nfull,1,");
         write(r / "trials.csv",
               csv.substr(0, second + 1) + csv.substr(csv.find('\n') + 1, second - csv.find('\n')));
         return grid_resume(d);
       },
       "appears twice"},
      {"5", "wrong header and a torn last line",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         write(r / "trials.csv",
               replace_first(slurp((r / "trials.csv").string()), "controller,", "kontroller,") +
                   "full,7,0");
         return grid_resume(d);
       },
       "trials.csv:1"},
      {"5", "row naming an unknown controller",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         write(r / "trials.csv",
               replace_first(slurp((r / "trials.csv").string()), "\nfull,1,", "\nbanana,1,"));
         return grid_resume(d);
       },
       "banana"},
      // 6: merge of an incomplete study
      {"6", "merge with a shard missing",
       [](const fs::path& d, const fs::path& s) {
         return "merge " + (s / "shard0").string() + " --out " + (d / "results").string();
       },
       "controller full"},
      {"6", "shard summary of the wrong JSON type",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         write(d / "shard0" / "summary.json", "{\"scenario\": 5, \"controllers\": []}\n");
         return "merge " + (d / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "results").string();
       },
       "summary.json"},
      // 1: filesystem errors
      {"1", "--out naming a file",
       [](const fs::path& d, const fs::path&) {
         write(d / "file", "x");
         return "grid --scenario " + kGrid + kTiny + " --out " + (d / "file").string();
       },
       "--out"},
      {"1", "--out empty",
       [](const fs::path&, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --out ''";
       },
       "--out"},
      {"1", "--out under /proc",
       [](const fs::path&, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --out /proc/reflexgrasp_results";
       },
       "/proc/reflexgrasp_results"},
      {"1", "--out a symlink loop",
       [](const fs::path& d, const fs::path&) {
         fs::create_symlink(d / "loop", d / "loop");
         return "grid --scenario " + kGrid + kTiny + " --out " + (d / "loop").string();
       },
       "loop"},
      {"1", "render --out naming a directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "video");
         return "render --scenario " + kTable + " --out " + (d / "video").string();
       },
       "--out"},
      {"1", "render --frames naming a file",
       [](const fs::path& d, const fs::path&) {
         write(d / "frames", "x");
         return "render --scenario " + kTable + " --out " + (d / "v.mp4").string() + " --frames " +
                (d / "frames").string();
       },
       "--frames"},
      {"1", "merge --out naming a file",
       [](const fs::path& d, const fs::path& s) {
         write(d / "file", "x");
         return "merge " + (s / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "file").string();
       },
       "--out"},
      // 2: unbounded or non-regular inputs
      {"2", "--scenario /dev/zero",
       [](const fs::path&, const fs::path&) { return std::string("run --scenario /dev/zero"); },
       "/dev/zero"},
      {"2", "--scenario a directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "scen");
         return "run --scenario " + (d / "scen").string();
       },
       "--scenario"},
      {"2", "--scenario a FIFO",
       [](const fs::path& d, const fs::path&) {
         ::mkfifo((d / "fifo").c_str(), 0600);
         return "run --scenario " + (d / "fifo").string();
       },
       "fifo"},
      {"2", "model.scene /dev/zero",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.scene=/dev/zero";
       },
       "model.scene"},
      {"2", "model.scene an empty file",
       [](const fs::path& d, const fs::path&) {
         write(d / "empty.xml", "");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "empty.xml").string();
       },
       "model.scene"},
      {"2", "model.scene a directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "scene.xml");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "scene.xml").string();
       },
       "model.scene"},
      // 3: model errors
      {"3", "malformed MJCF in one line",
       [](const fs::path& d, const fs::path&) {
         write(d / "bad.xml", "<mujoco>\n  <worldbody>\n    <geom type=\"nope\"/>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "bad.xml").string();
       },
       "bad.xml"},
      {"3", "scene file name with a quote",
       [](const fs::path& d, const fs::path&) {
         // the name is never spliced into XML (sim/model_files.h): the file itself is read
         write(d / "a\"b.xml", "<mujoco><worldbody><geom type=\"nope\"/></worldbody></mujoco>\n");
         return "run --scenario " + kTable + " --set 'model.scene=" + (d / "a\"b.xml").string() +
                "'";
       },
       "a\"b.xml: MuJoCo cannot load the model: XML Error: invalid keyword: 'nope'"},
      // 4: the files a model reads, by one rule (README "Model files")
      {"4", "an include the scene's own directory lacks",
       [](const fs::path& d, const fs::path&) {
         // models/scenes/table.xml copied as is: its ../platform.xml is not beside the copy (the
         // repo's copy was read instead, without a word)
         fs::create_directories(d / "mine");
         write(d / "mine" / "scene.xml", slurp(kSource + "/models/scenes/table.xml"));
         return "run --scenario " + kTable +
                " --set model.scene=" + (d / "mine" / "scene.xml").string();
       },
       "<include file=\"../platform.xml\">: no file"},
      {"4", "an include cycle",
       [](const fs::path& d, const fs::path&) {
         write(d / "a.xml", "<mujoco><include file=\"b.xml\"/></mujoco>\n");
         write(d / "b.xml", "<mujoco><include file=\"a.xml\"/></mujoco>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "a.xml").string();
       },
       "includes itself"},
      {"4", "a model file reading a mesh",
       [](const fs::path& d, const fs::path&) {
         write(d / "mesh.xml", "<mujoco><asset><mesh file=\"cup.stl\"/></asset></mujoco>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "mesh.xml").string();
       },
       "cup.stl"},
      {"4", "a relative model.scene the data root lacks",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.scene=scenes/table.xml";
       },
       "model.scene: file not found"},
      {"4", "merge of a shard whose model_files are of the wrong shape",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         const std::string json = slurp((d / "shard0" / "summary.json").string());
         write(d / "shard0" / "summary.json",
               json.substr(0, json.rfind('}')) + ", \"model_files\": 5}\n");
         return "merge " + (d / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "results").string();
       },
       "model_files"},
      // 7: unbounded sizes
      {"7", "a 12M-trial grid without --allow-large",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid +
                " --set grid.step=0.001 --set 'grid.x_range=[-1,1]' --set "
                "'grid.y_range=[-1,1]' --quiet --out " +
                (d / "results").string();
       },
       "--allow-large"},
      {"7", "an --allow-large grid beyond what trials.csv can index",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid +
                " --set grid.step=0.00001 --set 'grid.x_range=[-1,1]' --set "
                "'grid.y_range=[-1,1]' --allow-large --quiet --out " +
                (d / "results").string();
       },
       "grid.step"},
      // 8: CLI options
      {"8", "render --samples -5",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --samples -5 --out " + (d / "v.mp4").string();
       },
       "--samples"},
      {"8", "emulate --wrong-id wrapping",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --wrong-id 4294967297:5 --duration 0.1";
       },
       "--wrong-id"},
      {"8", "emulate --duration -1",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --duration -1";
       },
       "--duration"},
      {"8", "run --transport with the sim backend",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --transport udp:127.0.0.1:9";
       },
       "--transport"},
      {"8", "unknown subcommand",
       [](const fs::path&, const fs::path&) { return std::string("frobnicate --out x"); },
       "frobnicate"},
      {"8", "CLI11 parse error",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + " --jobs many --out " + (d / "results").string();
       },
       "--jobs"},
      {"8", "duplicate YAML key",
       [](const fs::path& d, const fs::path&) {
         write(d / "dup.yaml", slurp(kSource + "/test/fuzz/corpus/scenario/"
                                               "regress-duplicate-key.yaml"));
         return "run --scenario " + (d / "dup.yaml").string();
       },
       "seed"},
      {"8", "clutter.kinds=banana",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --set clutter.kinds=banana --out " +
                (d / "results").string();
       },
       "clutter.kinds"},
      {"8", "clutter.top_down_classes naming no object class",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter +
                " --set 'clutter.top_down_classes=bowl, plate' --out " + (d / "results").string();
       },
       "clutter.top_down_classes: unknown entry 'plate' (expected cup|apple|can|bowl|coffee)"},
      {"8", "clutter home pose unreachable",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --set 'arm.home_palm=[3,3,3]' --out " +
                (d / "results").string();
       },
       "arm.home_palm"},
      // 9: a UDP host by name only when asked for (udp+resolve:)
      {"9", "emulate --transport naming a host",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --transport udp:localhost:5000 --duration 0.1";
       },
       "udp+resolve:localhost:5000"},
  };
}

TEST(BadInput, EveryCaseIsRefusedInOneLineAndTouchesNothing) {
  const fs::path root = rg::testing::test_temp_path("_cases");
  fs::remove_all(root);
  fs::create_directories(root);
  // the finished study the resume and merge cases start from: two shards and their merge
  const fs::path study = root / "study";
  for (const char* k : {"0", "1"}) {
    const CliResult r = run_cli("grid --scenario " + kGrid + kTiny + " --shard " + k + "/2 --out " +
                                (study / ("shard" + std::string(k))).string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const CliResult merged =
      run_cli("merge " + (study / "shard0").string() + " " + (study / "shard1").string() +
              " --out " + (study / "whole").string());
  ASSERT_EQ(merged.code, 0) << merged.err;
  // the results name the model files that ran (README "Model files"), the merge its shards'
  for (const char* d : {"shard0", "whole"}) {
    const std::string summary = slurp((study / d / "summary.json").string());
    EXPECT_NE(summary.find("\"model_files\""), std::string::npos) << d;
    EXPECT_NE(summary.find("\"path\": \"models/platform.xml\""), std::string::npos) << d;
  }
  const auto study_before = snapshot(study);

  int tried = 0, clean = 0;
  for (const Case& c : cases()) {
    SCOPED_TRACE(std::string("class ") + c.klass + ": " + c.what);
    const fs::path dir = root / ("case" + std::to_string(tried++));
    fs::create_directories(dir);
    const std::string args = c.setup(dir, study);
    const auto before = snapshot(dir);
    const CliResult r = run_cli(args);
    const bool ok = r.code == 2 && line_count(r.err) == 1 &&
                    r.err.find(c.needle) != std::string::npos && snapshot(dir) == before;
    clean += ok;
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(line_count(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_TRUE(snapshot(dir) == before) << args << ": the directory changed";
  }
  EXPECT_TRUE(snapshot(study) == study_before) << "a case changed the study it read";
  std::printf("bad inputs tried: %d, refused cleanly: %d\n", tried, clean);
  EXPECT_EQ(clean, tried);
}

}  // namespace
