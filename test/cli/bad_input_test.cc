// docs/cli.md "Bad input": one test per bad input (a TEST_P row, filterable by its name, e.g.
// --gtest_filter='*I31_A_*'), each refused with its exit code (2 for a bad input, 1 for a file
// system failure) and exactly one stderr line naming the input, with the case's directory (the
// results directories and every file given to the command) and the shared study byte-identical
// before and after. The rows of issue 14 are its classes 1-9, those of issue 31 its causes A-M;
// every row of issue 31 failed before its fix.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "support/cli_runner.h"
#include "support/file_text.h"
#include "support/temp_dir.h"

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
// a CAN run that is refused before it opens its bus (nothing listens on port 9)
const std::string kCan = "run --scenario " + kTable + " --backend=can --transport udp:127.0.0.1:9";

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
  using Setup = std::function<std::string(const std::filesystem::path& dir,
                                          const std::filesystem::path& study)>;
  Case(const char* klass_, const char* name_, Setup setup_, std::string needle_, int code_ = 2,
       std::string env_ = "")
      : klass(klass_),
        name(name_),
        setup(std::move(setup_)),
        needle(std::move(needle_)),
        code(code_),
        env(std::move(env_)) {}
  const char* klass;  // the issue and its class or cause: "14.5", "31.A"
  const char* name;   // the test's name after the class
  // prepares files under `dir` (the study shards are in `study`) and returns the arguments;
  // "SKIP: why" when this machine cannot make the case
  Setup setup;
  std::string needle;  // the input the message must name
  int code;            // 2: a bad input; 1: a file system failure
  std::string env;     // run_cli_env's prefix: what the command runs under
};

// The command with at most 1 KiB per file it writes, writes beyond failing (EFBIG, SIGXFSZ
// ignored): a disk that fills while the study runs.
const std::string kFileLimit = "sh -c 'trap \"\" XFSZ; ulimit -f 1; exec \"$0\" \"$@\"'";

// gtest prints a failing row by its class and name
void PrintTo(const Case& c, std::ostream* os) { *os << c.klass << " " << c.name; }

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

// dir/results/trials.csv with its first data row edited by `edit`
std::string resume_with_row(const fs::path& d, const fs::path& s,
                            const std::function<std::string(std::string)>& edit) {
  const fs::path r = copy_study(d, s);
  const std::string csv = slurp((r / "trials.csv").string());
  const auto first = csv.find('\n') + 1;
  const auto second = csv.find('\n', first);
  write(r / "trials.csv",
        csv.substr(0, first) + edit(csv.substr(first, second - first)) + csv.substr(second));
  return grid_resume(d);
}

// the row's field `column` (0-based) replaced by `value`
std::string with_field(const std::string& row, int column, const std::string& value) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : row) {
    if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(cur);
  f[static_cast<std::size_t>(column)] = value;
  std::string out;
  for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
  return out;
}

// the 0-based index of `name` in trials.csv's header
int column_of(const fs::path& study, const std::string& name) {
  const std::string csv = slurp((study / "whole" / "trials.csv").string());
  const std::string header = csv.substr(0, csv.find('\n'));
  int i = 0;
  std::size_t pos = 0;
  while (true) {
    const auto comma = header.find(',', pos);
    if (header.substr(pos, comma - pos) == name) return i;
    if (comma == std::string::npos) return -1;
    pos = comma + 1;
    ++i;
  }
}

std::vector<Case> issue14_cases() {
  return {
      // 5: results directories a bad run could damage
      {"14.5", "duplicate_controllers",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kCells + " --controllers full,full --out " +
                (d / "results").string();
       },
       "--controllers"},
      {"14.5", "set_up_failure_unreachable_home_claims_nothing",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny +
                " --set task.start_at_pregrasp=false --set 'arm.home_palm=[3,3,3]' --out " +
                (d / "results").string();
       },
       "arm.home_palm"},
      {"29", "set_up_failure_unreachable_pregrasp_claims_nothing",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --set 'task.target_xy=[1.5,0]' --out " +
                (d / "results").string();
       },
       "pre-grasp"},
      {"14.5", "broken_model_claims_nothing",
       [](const fs::path& d, const fs::path&) {
         write(d / "broken.xml", "<mujoco><worldbody><geom type=\"nope\"/></worldbody></mujoco>\n");
         return "grid --scenario " + kGrid + kTiny +
                " --set model.scene=" + (d / "broken.xml").string() + " --out " +
                (d / "results").string();
       },
       "broken.xml"},
      {"14.5", "trials_without_scenario_yaml",
       [](const fs::path& d, const fs::path& s) {
         fs::remove(copy_study(d, s) / "scenario.yaml");
         return grid_resume(d);
       },
       "trials.csv"},
      {"14.5", "duplicated_row_with_a_trial_missing",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         const std::string csv = slurp((r / "trials.csv").string());
         const auto second = csv.find("\nfull,1,");
         write(r / "trials.csv",
               csv.substr(0, second + 1) + csv.substr(csv.find('\n') + 1, second - csv.find('\n')));
         return grid_resume(d);
       },
       "appears twice"},
      {"14.5", "wrong_header_and_a_torn_last_line",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         write(r / "trials.csv",
               replace_first(slurp((r / "trials.csv").string()), "controller,", "kontroller,") +
                   "full,7,0");
         return grid_resume(d);
       },
       "trials.csv:1"},
      {"14.5", "row_naming_an_unknown_controller",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         write(r / "trials.csv",
               replace_first(slurp((r / "trials.csv").string()), "\nfull,1,", "\nbanana,1,"));
         return grid_resume(d);
       },
       "banana"},
      // 6: merge of an incomplete study
      {"14.6", "merge_with_a_shard_missing",
       [](const fs::path& d, const fs::path& s) {
         return "merge " + (s / "shard0").string() + " --out " + (d / "results").string();
       },
       "controller full"},
      {"14.6", "shard_summary_of_the_wrong_JSON_type",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         write(d / "shard0" / "summary.json", "{\"scenario\": 5, \"controllers\": []}\n");
         return "merge " + (d / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "results").string();
       },
       "summary.json"},
      // 1: filesystem errors
      {"14.1", "out_naming_a_file",
       [](const fs::path& d, const fs::path&) {
         write(d / "file", "x");
         return "grid --scenario " + kGrid + kTiny + " --out " + (d / "file").string();
       },
       "--out"},
      {"14.1", "out_empty",
       [](const fs::path&, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --out ''";
       },
       "--out"},
      {"14.1", "out_under_proc",
       [](const fs::path&, const fs::path&) {
         return "grid --scenario " + kGrid + kTiny + " --out /proc/reflexgrasp_results";
       },
       "/proc/reflexgrasp_results"},
      {"14.1", "out_a_symlink_loop",
       [](const fs::path& d, const fs::path&) {
         fs::create_symlink(d / "loop", d / "loop");
         return "grid --scenario " + kGrid + kTiny + " --out " + (d / "loop").string();
       },
       "loop"},
      {"14.1", "render_out_naming_a_directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "video");
         return "render --scenario " + kTable + " --out " + (d / "video").string();
       },
       "--out"},
      {"14.1", "render_frames_naming_a_file",
       [](const fs::path& d, const fs::path&) {
         write(d / "frames", "x");
         return "render --scenario " + kTable + " --out " + (d / "v.mp4").string() + " --frames " +
                (d / "frames").string();
       },
       "--frames"},
      {"14.1", "merge_out_naming_a_file",
       [](const fs::path& d, const fs::path& s) {
         write(d / "file", "x");
         return "merge " + (s / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "file").string();
       },
       "--out"},
      // 2: unbounded or non-regular inputs
      {"14.2", "scenario_dev_zero",
       [](const fs::path&, const fs::path&) { return std::string("run --scenario /dev/zero"); },
       "/dev/zero"},
      {"14.2", "scenario_a_directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "scen");
         return "run --scenario " + (d / "scen").string();
       },
       "--scenario"},
      {"14.2", "scenario_a_FIFO",
       [](const fs::path& d, const fs::path&) {
         ::mkfifo((d / "fifo").c_str(), 0600);
         return "run --scenario " + (d / "fifo").string();
       },
       "fifo"},
      {"14.2", "model_scene_dev_zero",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.scene=/dev/zero";
       },
       "model.scene"},
      {"14.2", "model_scene_an_empty_file",
       [](const fs::path& d, const fs::path&) {
         write(d / "empty.xml", "");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "empty.xml").string();
       },
       "model.scene"},
      {"14.2", "model_scene_a_directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directory(d / "scene.xml");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "scene.xml").string();
       },
       "model.scene"},
      // 3: model errors
      {"14.3", "malformed_MJCF_in_one_line",
       [](const fs::path& d, const fs::path&) {
         write(d / "bad.xml", "<mujoco>\n  <worldbody>\n    <geom type=\"nope\"/>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "bad.xml").string();
       },
       "bad.xml"},
      {"14.3", "scene_file_name_with_a_quote",
       [](const fs::path& d, const fs::path&) {
         // the name is never spliced into XML (sim/model_files.h): the file itself is read
         write(d / "a\"b.xml", "<mujoco><worldbody><geom type=\"nope\"/></worldbody></mujoco>\n");
         return "run --scenario " + kTable + " --set 'model.scene=" + (d / "a\"b.xml").string() +
                "'";
       },
       "a\"b.xml: MuJoCo cannot load the model: XML Error: invalid keyword: 'nope'"},
      // 4: the files a model reads, by one rule (docs/cli.md "Model files")
      {"14.4", "an_include_the_scene_s_own_directory_lacks",
       [](const fs::path& d, const fs::path&) {
         // models/scenes/table.xml copied as is: its ../platform.xml is not beside the copy (the
         // repo's copy was read instead, without a word)
         fs::create_directories(d / "mine");
         write(d / "mine" / "scene.xml", slurp(kSource + "/models/scenes/table.xml"));
         return "run --scenario " + kTable +
                " --set model.scene=" + (d / "mine" / "scene.xml").string();
       },
       "<include file=\"../platform.xml\">: no file"},
      {"14.4", "an_include_cycle",
       [](const fs::path& d, const fs::path&) {
         write(d / "a.xml", "<mujoco><include file=\"b.xml\"/></mujoco>\n");
         write(d / "b.xml", "<mujoco><include file=\"a.xml\"/></mujoco>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "a.xml").string();
       },
       "includes itself"},
      {"14.4", "a_model_file_reading_a_mesh",
       [](const fs::path& d, const fs::path&) {
         write(d / "mesh.xml", "<mujoco><asset><mesh file=\"cup.stl\"/></asset></mujoco>\n");
         return "run --scenario " + kTable + " --set model.scene=" + (d / "mesh.xml").string();
       },
       "cup.stl"},
      {"14.4", "a_relative_model_scene_the_data_root_lacks",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.scene=scenes/table.xml";
       },
       "model.scene: file not found"},
      {"14.4", "merge_of_a_shard_whose_model_files_are_of_the_wrong_shape",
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
      {"14.7", "a_12M_trial_grid_without_allow_large",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid +
                " --set grid.step=0.001 --set 'grid.x_range=[-1,1]' --set "
                "'grid.y_range=[-1,1]' --quiet --out " +
                (d / "results").string();
       },
       "--allow-large"},
      {"14.7", "an_allow_large_grid_beyond_what_trials_csv_can_index",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid +
                " --set grid.step=0.00001 --set 'grid.x_range=[-1,1]' --set "
                "'grid.y_range=[-1,1]' --allow-large --quiet --out " +
                (d / "results").string();
       },
       "grid.step"},
      // 8: CLI options
      {"14.8", "render_samples_5",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --samples -5 --out " + (d / "v.mp4").string();
       },
       "--samples"},
      {"14.8", "emulate_wrong_id_wrapping",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --wrong-id 4294967297:5 --duration 0.1";
       },
       "--wrong-id"},
      {"14.8", "emulate_duration_1",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --duration -1";
       },
       "--duration"},
      {"14.8", "run_transport_with_the_sim_backend",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --transport udp:127.0.0.1:9";
       },
       "--transport"},
      {"14.8", "unknown_subcommand",
       [](const fs::path&, const fs::path&) { return std::string("frobnicate --out x"); },
       "frobnicate"},
      {"14.8", "CLI11_parse_error",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + " --jobs many --out " + (d / "results").string();
       },
       "--jobs"},
      {"14.8", "duplicate_YAML_key",
       [](const fs::path& d, const fs::path&) {
         write(d / "dup.yaml", slurp(kSource + "/test/fuzz/corpus/scenario/"
                                               "regress-duplicate-key.yaml"));
         return "run --scenario " + (d / "dup.yaml").string();
       },
       "seed"},
      {"14.8", "clutter_kinds_banana",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --set clutter.kinds=banana --out " +
                (d / "results").string();
       },
       "clutter.kinds"},
      {"14.8", "clutter_top_down_classes_naming_no_object_class",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter +
                " --set 'clutter.top_down_classes=bowl, plate' --out " + (d / "results").string();
       },
       "clutter.top_down_classes: unknown entry 'plate' (expected cup|apple|can|bowl|coffee)"},
      {"14.8", "clutter_home_pose_unreachable",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --set 'arm.home_palm=[3,3,3]' --out " +
                (d / "results").string();
       },
       "arm.home_palm"},
      // 9: a UDP host by name only when asked for (udp+resolve:)
      {"14.9", "emulate_transport_naming_a_host",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --transport udp:localhost:5000 --duration 0.1";
       },
       "udp+resolve:localhost:5000"},
  };
}

std::vector<Case> issue31_cases() {
  return {
      // A: a single-file output never replaces an input or a study's file; --force for the rest
      {"31.A", "render_out_onto_a_studys_trials_csv",
       [](const fs::path& d, const fs::path& s) {
         return "render --scenario " + kTable + " --out " +
                (copy_study(d, s) / "trials.csv").string() + " --force";
       },
       "would replace a file of the grid study"},
      {"31.A", "run_video_onto_a_studys_summary",
       [](const fs::path& d, const fs::path& s) {
         return "run --scenario " + kTable + " --video " +
                (copy_study(d, s) / "summary.json").string();
       },
       "--video"},
      {"31.A", "info_save_xml_onto_a_studys_scenario",
       [](const fs::path& d, const fs::path& s) {
         return "info --save-xml " + (copy_study(d, s) / "scenario.yaml").string() + " --force";
       },
       "--save-xml"},
      {"31.A", "can_records_onto_a_studys_trials_csv",
       [](const fs::path& d, const fs::path& s) {
         return kCan + " --records " + (copy_study(d, s) / "trials.csv").string();
       },
       "--records"},
      {"31.A", "render_out_onto_its_own_scenario",
       [](const fs::path& d, const fs::path&) {
         fs::copy_file(kTable, d / "s.yaml");
         return "render --scenario " + (d / "s.yaml").string() + " --out " +
                (d / "s.yaml").string() + " --force";
       },
       "is an input of this command"},
      {"31.A", "render_out_onto_the_model_scene",
       [](const fs::path& d, const fs::path&) {
         fs::copy(kSource + "/models", d / "models", fs::copy_options::recursive);
         const std::string scene = (d / "models" / "scenes" / "table.xml").string();
         return "render --scenario " + kTable + " --set model.scene=" + scene + " --out " + scene +
                " --force";
       },
       "is an input of this command"},
      {"31.A", "render_out_an_existing_file_without_force",
       [](const fs::path& d, const fs::path&) {
         write(d / "v.mp4", "an earlier video");
         return "render --scenario " + kTable + " --out " + (d / "v.mp4").string();
       },
       "--force"},
      {"31.A", "info_save_xml_an_existing_file_without_force",
       [](const fs::path& d, const fs::path&) {
         write(d / "m.xml", "<mujoco/>");
         return "info --save-xml " + (d / "m.xml").string();
       },
       "--force"},
      // B: an output directory is never an input or another kind's results
      {"31.B", "merge_out_one_of_its_shards",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         return "merge --out " + (d / "shard0").string() + " " + (d / "shard0").string() + " " +
                (s / "shard1").string();
       },
       "is also a shard given to merge"},
      {"31.B", "merge_out_a_study_with_other_rows",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "results", fs::copy_options::recursive);
         return "merge " + (s / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "results").string();
       },
       "holds trials of its own"},
      {"31.B", "bandwidth_out_a_tune_run",
       [](const fs::path& d, const fs::path&) {
         fs::create_directories(d / "tuned" / "evals");
         write(d / "tuned" / "tune.json", "{}\n");
         return "bandwidth --scenario " + kGrid + kTiny + " --out " + (d / "tuned").string();
       },
       "holds a tune run"},
      {"31.B", "prob_out_a_bandwidth_sweep_still_running",
       [](const fs::path& d, const fs::path& s) {
         fs::create_directories(d / "sweep");
         fs::copy(s / "whole", d / "sweep" / "latency_10ms", fs::copy_options::recursive);
         return "prob --scenario " + kGrid + kTiny + " --repeats 1 --out " + (d / "sweep").string();
       },
       "holds a bandwidth sweep"},
      {"31.B", "grid_out_a_clutter_study",
       [](const fs::path& d, const fs::path&) {
         fs::create_directories(d / "clutter");
         write(d / "clutter" / "trials.csv", "scene,attempt,object\n");
         return "grid --scenario " + kGrid + kTiny + " --out " + (d / "clutter").string();
       },
       "holds a clutter study"},
      {"31.B", "tune_out_a_grid_study",
       [](const fs::path& d, const fs::path& s) {
         copy_study(d, s);
         return "tune --scenario " + kGrid + kCells + " --params reflex.k_out,reflex.k_in " +
                "--budget 4 --out " + (d / "results").string();
       },
       "holds a grid study"},
      {"31.B", "render_frames_a_study",
       [](const fs::path& d, const fs::path& s) {
         return "render --scenario " + kTable + " --out " + (d / "v.mp4").string() + " --frames " +
                copy_study(d, s).string();
       },
       "--frames"},
      // D: a study file that cannot be written is found before any trial runs
      {"31.D", "resume_onto_an_immutable_trials_csv",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         // drop a row so that resume has a trial to append
         const std::string csv = slurp((r / "trials.csv").string());
         write(r / "trials.csv", csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1));
         if (std::system(("chattr +i " + (r / "trials.csv").string() + " 2>/dev/null").c_str()) !=
             0) {
           return std::string("SKIP: chattr +i is not supported here");
         }
         return grid_resume(d);
       },
       "not readable and writable"},
      {"31.D", "resume_with_summary_json_a_directory",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         fs::remove(r / "summary.json");
         fs::create_directory(r / "summary.json");
         return grid_resume(d);
       },
       "summary.json: not a regular file"},
      {"31.D", "resume_whose_append_fails_mid_run",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         const std::string csv = slurp((r / "trials.csv").string());
         write(r / "trials.csv", csv.substr(0, csv.rfind('\n', csv.size() - 2) + 1));
         return grid_resume(d);
       },
       "trials.csv: write failed", 1, kFileLimit},
      {"31.D", "a_new_study_whose_first_write_fails",
       [](const fs::path& d, const fs::path&) { return grid_resume(d); }, "scenario.yaml", 1,
       kFileLimit},
      {"31.D", "clutter_with_summary_json_a_directory",
       [](const fs::path& d, const fs::path&) {
         fs::create_directories(d / "results" / "summary.json");
         return "clutter --scenario " + kClutter + " --attempts 1 --quiet --out " +
                (d / "results").string();
       },
       "summary.json: not a regular file"},
      // E: what a study writes, its loader accepts
      {"31.E", "bandwidth_latency_beyond_the_sensors_range",
       [](const fs::path& d, const fs::path&) {
         return "bandwidth --scenario " + kGrid + kTiny + " --latencies 1000 --out " +
                (d / "results").string();
       },
       "--latencies 1000: makes sensors.tof_latency"},
      {"31.E", "bandwidth_controller_rate_beyond_its_key",
       [](const fs::path& d, const fs::path&) {
         return "bandwidth --scenario " + kGrid + kTiny + " --controller-rates 900000 --out " +
                (d / "results").string();
       },
       "--controller-rates 900000"},
      // F: tune tunes the controller, never its yardstick
      {"31.F", "tune_params_grid_step",
       [](const fs::path& d, const fs::path&) {
         return "tune --scenario " + kGrid + kCells +
                " --params reflex.k_out,grid.step --budget 4 --out " + (d / "results").string();
       },
       "--params grid.step: not a parameter of the controller"},
      {"31.F", "tune_params_object_mass",
       [](const fs::path& d, const fs::path&) {
         return "tune --scenario " + kGrid + kCells +
                " --params object.mass,reflex.k_in --budget 4 --out " + (d / "results").string();
       },
       "--params object.mass"},
      // G: resume keeps only rows as the writer writes them
      {"31.G", "resume_a_nan_peak_force",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "peak_force_n");
         return resume_with_row(d, s, [c](std::string row) { return with_field(row, c, "nan"); });
       },
       "peak_force_n: 'nan' is not a finite number"},
      {"31.G", "resume_an_inf_measured_column",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "obj_end_z_mm");
         return resume_with_row(d, s, [c](std::string row) { return with_field(row, c, "inf"); });
       },
       "obj_end_z_mm"},
      {"31.G", "resume_a_dx_that_contradicts_its_cell",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "dx_mm");
         return resume_with_row(d, s, [c](std::string row) { return with_field(row, c, "12.50"); });
       },
       "dx_mm 12.5 contradicts its cell"},
      {"31.G", "resume_a_cell_index_that_contradicts_ix",
       [](const fs::path& d, const fs::path& s) {
         const int ix = column_of(s, "ix");
         return resume_with_row(d, s, [ix](std::string row) { return with_field(row, ix, "0"); });
       },
       "is cell"},
      {"31.G", "resume_crlf_rows",
       [](const fs::path& d, const fs::path& s) {
         const fs::path r = copy_study(d, s);
         write(r / "trials.csv",
               std::regex_replace(slurp((r / "trials.csv").string()), std::regex("\n"), "\r\n"));
         return grid_resume(d);
       },
       "CRLF"},
      {"31.G", "resume_a_number_not_as_written",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "trial_time_s");
         return resume_with_row(d, s, [c](std::string row) { return with_field(row, c, "1.5"); });
       },
       "trial_time_s: '1.5' is not as reflexgrasp writes it"},
      {"31.G", "resume_an_integer_with_a_plus",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "regrasps");
         return resume_with_row(d, s, [c](std::string row) { return with_field(row, c, "+0"); });
       },
       "regrasps"},
      // found by the probe of issue 31
      {"31.G", "resume_a_number_in_quotes",
       [](const fs::path& d, const fs::path& s) {
         const int c = column_of(s, "dx_mm");
         return resume_with_row(d, s, [c](std::string row) {
           // the field as written, in quotes: the same number, not as the writer writes it
           std::string field = row;
           for (int k = 0; k < c; ++k) field = field.substr(field.find(',') + 1);
           return with_field(row, c, "\"" + field.substr(0, field.find(',')) + "\"");
         });
       },
       "a field quoted that reflexgrasp writes without quotes"},
      {"31.G", "clutter_onto_an_earlier_clutter_run",
       [](const fs::path& d, const fs::path&) {
         fs::create_directories(d / "results");
         write(d / "results" / "trials.csv", "scene,attempt,object\n0,0,cup\n");
         return "clutter --scenario " + kClutter + " --attempts 1 --quiet --out " +
                (d / "results").string();
       },
       "holds the attempts of an earlier clutter run"},
      {"31.G", "merge_a_shard_row_whose_dx_contradicts_its_cell",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         const std::string csv = slurp((d / "shard0" / "trials.csv").string());
         const auto first = csv.find('\n') + 1;
         const auto second = csv.find('\n', first);
         write(d / "shard0" / "trials.csv",
               csv.substr(0, first) +
                   with_field(csv.substr(first, second - first), column_of(s, "dy_mm"), "50.00") +
                   csv.substr(second));
         return "merge " + (d / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "merged").string();
       },
       "dy_mm 50 contradicts its cell"},
      // H: the loader
      {"31.H", "a_second_yaml_document",
       [](const fs::path& d, const fs::path&) {
         write(d / "two.yaml", "seed: 1\n---\nseed: 2\n");
         return "run --scenario " + (d / "two.yaml").string();
       },
       "two.yaml:3: a second YAML document"},
      // found by scripts/probe-bad-input.sh: the model's own checks name where the path was given
      {"31.M", "a_missing_scene_names_its_file_and_line",
       [](const fs::path& d, const fs::path&) {
         write(d / "scene.yaml", "seed: 1\nmodel:\n  scene: models/scenes/nope.xml\n");
         return "run --scenario " + (d / "scene.yaml").string();
       },
       "scene.yaml:3: model.scene: file not found: 'models/scenes/nope.xml'"},
      {"31.M", "a_scene_given_by_set_says_so",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.scene=/dev/null";
       },
       "--set model.scene /dev/null: is not a regular file"},
      {"31.H", "a_line_starting_with_a_comma",
       [](const fs::path& d, const fs::path&) {
         write(d / "comma.yaml", ",eed: 1\nmodel:\n  timestep:: 1 0.001\nseed: 2");
         return "run --scenario " + (d / "comma.yaml").string();
       },
       "comma.yaml:1: malformed YAML: the parser cannot read on from here"},
      {"31.H", "a_set_value_starting_with_a_comma",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set seed=,1";
       },
       "--set seed: malformed YAML: the parser cannot read on from here"},
      {"31.H", "a_key_nested_and_dotted",
       [](const fs::path& d, const fs::path&) {
         write(d / "dup.yaml", "object: {mass: 0.12}\nobject.mass: 0.3\n");
         return "run --scenario " + (d / "dup.yaml").string();
       },
       "dup.yaml:2: object.mass: given twice (also at"},
      {"31.H", "a_key_dotted_then_nested",
       [](const fs::path& d, const fs::path&) {
         write(d / "dup.yaml", "rates.sensor_hz: 100\nrates:\n  sensor_hz: 200\n");
         return "run --scenario " + (d / "dup.yaml").string();
       },
       "rates.sensor_hz: given twice"},
      {"31.H", "a_nul_inside_model_scene",
       [](const fs::path& d, const fs::path&) {
         write(d / "nul.yaml", "model:\n  scene: \"scenes/table.xml\\0.bak\"\n");
         return "run --scenario " + (d / "nul.yaml").string();
       },
       "model.scene: a control character (\\x00)"},
      {"31.H", "a_line_break_inside_a_list_entry",
       [](const fs::path& d, const fs::path&) {
         write(d / "lf.yaml", "grid:\n  controllers: [\"full\\nbaseline\"]\n");
         return "run --scenario " + (d / "lf.yaml").string();
       },
       "grid.controllers: a control character"},
      {"31.H", "a_tab_in_a_set_value",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set \"$(printf 'clutter.camera=d435i\\tx')\"";
       },
       "--set clutter.camera: a control character"},
      {"31.H", "a_second_document_in_a_set_value",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set \"$(printf 'seed=1\\n---\\n2')\"";
       },
       "--set seed: a second YAML document"},
      {"31.H", "the_same_key_set_twice",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set seed=1 --set seed=2";
       },
       "--set seed: given twice"},
      // I: an empty value is not "not given"
      {"31.I", "controllers_empty",
       [](const fs::path& d, const fs::path&) {
         return "grid --scenario " + kGrid + kCells + " --controllers '' --out " +
                (d / "results").string();
       },
       "--controllers: an empty value"},
      {"31.I", "tune_params_empty",
       [](const fs::path& d, const fs::path&) {
         return "tune --scenario " + kGrid + kCells + " --params '' --out " +
                (d / "results").string();
       },
       "--params: an empty value"},
      {"31.I", "set_empty",
       [](const fs::path&, const fs::path&) { return "run --scenario " + kTable + " --set ''"; },
       "--set: an empty value"},
      {"31.I", "scenario_empty",
       [](const fs::path&, const fs::path&) { return std::string("run --scenario ''"); },
       "--scenario: an empty value"},
      {"31.I", "merge_shard_empty",
       [](const fs::path& d, const fs::path& s) {
         return "merge '' " + (s / "shard0").string() + " --out " + (d / "results").string();
       },
       "shards: an empty value"},
      // J: every number option finite and in its range
      {"31.J", "render_lookat_nan",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --lookat nan,nan,nan --out " +
                (d / "v.mp4").string();
       },
       "--lookat: 'nan' is not a finite number"},
      {"31.J", "render_elevation_nan",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --elevation nan --out " + (d / "v.mp4").string();
       },
       "--elevation"},
      {"31.J", "render_azimuth_inf",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --azimuth inf --out " + (d / "v.mp4").string();
       },
       "--azimuth"},
      {"31.J", "render_width_zero",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --width 0 --out " + (d / "v.mp4").string();
       },
       "--width"},
      {"31.J", "clutter_video_attempts_negative",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --video " + (d / "v").string() +
                " --video-attempts -3 --out " + (d / "results").string();
       },
       "--video-attempts: Value -3 not in range 0 to 100000"},
      {"31.J", "run_watchdog_ms_nan",
       [](const fs::path&, const fs::path&) { return kCan + " --watchdog-ms nan"; },
       "--watchdog-ms"},
      {"31.J", "emulate_drop_replies_above_one",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --drop-replies 1.5 --duration 0.1";
       },
       "--drop-replies"},
      {"31.J", "bandwidth_latency_nan",
       [](const fs::path& d, const fs::path&) {
         return "bandwidth --scenario " + kGrid + kTiny + " --latencies 0,nan --out " +
                (d / "results").string();
       },
       "--latencies: 'nan' is not a finite number"},
      {"31.J", "emulate_fault_seed_empty_says_empty",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --fault-seed '' --duration 0.1";
       },
       "--fault-seed: an empty value"},
      {"31.M", "emulate_fault_seed_range_printed_short",
       [](const fs::path&, const fs::path&) {
         return "emulate --scenario " + kTable + " --fault-seed -1 --duration 0.1";
       },
       "--fault-seed: expected a whole number from 0 below 2^64, got '-1'"},
      {"31.J", "render_fps_beyond_a_double",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --fps 1e999 --out " + (d / "v.mp4").string();
       },
       "--fps"},
      // K: every range key ordered
      {"31.K", "clutter_region_x_reversed",
       [](const fs::path& d, const fs::path&) {
         return "clutter --scenario " + kClutter + " --set 'clutter.region_x=[0.9,0.3]' --out " +
                (d / "results").string();
       },
       "clutter.region_x: [0.9, 0.3] is reversed (min above max); fix: [0.3, 0.9]"},
      {"31.K", "grid_y_range_reversed_in_a_file",
       [](const fs::path& d, const fs::path&) {
         write(d / "s.yaml", "grid:\n  y_range: [0.05, -0.05]\n");
         return "grid --scenario " + (d / "s.yaml").string() + kTiny.substr(kCells.size()) +
                " --out " + (d / "results").string();
       },
       "s.yaml:2: grid.y_range: [0.05, -0.05] is reversed"},
      // L: every output path checked before the work
      {"31.L", "can_records_in_a_missing_directory",
       [](const fs::path&, const fs::path&) { return kCan + " --records /nonexistent/dir/r.csv"; },
       "--records /nonexistent/dir/r.csv"},
      {"31.L", "run_video_in_a_missing_directory_with_from",
       [](const fs::path& d, const fs::path& s) {
         return "run --from " + copy_study(d, s).string() +
                " --cell -1,0 --controller full --video /nonexistent/dir/v.mp4";
       },
       "--video"},
      {"31.L", "info_save_xml_in_a_missing_directory",
       [](const fs::path&, const fs::path&) {
         return std::string("info --save-xml /nonexistent/dir/m.xml");
       },
       "--save-xml /nonexistent/dir/m.xml"},
      // M: the right words
      {"31.M", "merge_overlapping_shards_names_both",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "again", fs::copy_options::recursive);
         return "merge " + (s / "shard0").string() + " " + (d / "again").string() + " " +
                (s / "shard1").string() + " --out " + (d / "results").string();
       },
       "(overlapping shards); fix: give each shard of the study once"},
      {"31.M", "merge_a_row_twice_in_one_shard_names_it",
       [](const fs::path& d, const fs::path& s) {
         fs::copy(s / "shard0", d / "shard0", fs::copy_options::recursive);
         const std::string csv = slurp((d / "shard0" / "trials.csv").string());
         write(d / "shard0" / "trials.csv", csv + csv.substr(csv.find('\n') + 1));
         return "merge " + (d / "shard0").string() + " " + (s / "shard1").string() + " --out " +
                (d / "results").string();
       },
       "shard0/trials.csv: controller full cell 0 appears twice; fix: delete one of the rows"},
      {"31.M", "info_save_xml_dev_null_names_save_xml",
       [](const fs::path&, const fs::path&) { return std::string("info --save-xml /dev/null"); },
       "--save-xml /dev/null: exists and is not a regular file"},
      {"31.M", "a_null_value_on_its_own_line",
       [](const fs::path& d, const fs::path&) {
         write(d / "null.yaml", "object:\n  mass:\nseed: 3\n");
         return "run --scenario " + (d / "null.yaml").string();
       },
       "null.yaml:2: object.mass: expected a number, got no value"},
      {"31.M", "a_list_for_a_number",
       [](const fs::path& d, const fs::path&) {
         write(d / "list.yaml", "seed: [1, 2]\n");
         return "run --scenario " + (d / "list.yaml").string();
       },
       "seed: expected a number, got a list"},
      {"31.M", "deep_nesting",
       [](const fs::path& d, const fs::path&) {
         write(d / "deep.yaml", std::string(5000, '[') + std::string(5000, ']') + "\n");
         return "run --scenario " + (d / "deep.yaml").string();
       },
       "deep.yaml:2: malformed YAML: nested too deeply"},
      {"31.M", "a_rate_above_physics_printed_short",
       [](const fs::path&, const fs::path&) {
         return "run --scenario " + kTable + " --set model.timestep=0.0025";
       },
       "1000 Hz is faster than the physics step (400 Hz)"},
      {"31.M", "a_cli_range_printed_short",
       [](const fs::path& d, const fs::path&) {
         return "render --scenario " + kTable + " --slowmo 5000 --out " + (d / "v.mp4").string();
       },
       "--slowmo: Value 5000 not in range 0.01 to 1000"},
  };
}

std::vector<Case> all_cases() {
  std::vector<Case> all = issue14_cases();
  for (Case& c : issue31_cases()) all.push_back(std::move(c));
  return all;
}

// The finished two-trial study the resume and merge cases start from (two shards and their
// merge), built once for every process of this binary (ctest runs each case in its own): under a
// lock, and named by the CLI's size and time, so a rebuilt CLI builds it anew.
fs::path shared_study() {
  struct stat cli {};
  ::stat(RG_CLI_PATH, &cli);
  const fs::path root =
      fs::path(rg::testing::test_root()) /
      ("bad_input_study_" + std::to_string(cli.st_size) + "_" + std::to_string(cli.st_mtim.tv_sec) +
       "_" + std::to_string(cli.st_mtim.tv_nsec));
  const int fd = ::open((root.string() + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0600);
  ::flock(fd, LOCK_EX);
  if (!fs::exists(root / "done")) {
    fs::remove_all(root);
    for (const char* k : {"0", "1"}) {
      const CliResult r = run_cli("grid --scenario " + kGrid + kTiny + " --shard " + k +
                                  "/2 --out " + (root / ("shard" + std::string(k))).string());
      EXPECT_EQ(r.code, 0) << r.err;
    }
    const CliResult merged =
        run_cli("merge " + (root / "shard0").string() + " " + (root / "shard1").string() +
                " --out " + (root / "whole").string());
    EXPECT_EQ(merged.code, 0) << merged.err;
    if (merged.code == 0) write(root / "done", "");
  }
  ::close(fd);  // and with it the lock
  return root;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRefusedInOneLineAndTouchesNothing) {
  const Case& c = GetParam();
  const fs::path study = shared_study();
  ASSERT_TRUE(fs::exists(study / "done")) << "the shared study could not be built";
  const auto study_before = snapshot(study);
  const fs::path dir = rg::testing::empty_dir("case");
  const std::string args = c.setup(dir, study);
  if (args.rfind("SKIP: ", 0) == 0) GTEST_SKIP() << args.substr(6);
  const auto before = snapshot(dir);
  const CliResult r = c.env.empty() ? run_cli(args) : rg::testing::run_cli_env(c.env, args);
  EXPECT_EQ(r.code, c.code) << args << "\n" << r.err;
  EXPECT_EQ(line_count(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(c.needle), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  // numbers are printed short: no bound in 309 digits
  EXPECT_FALSE(std::regex_search(r.err, std::regex("[0-9]{16}"))) << r.err;
  EXPECT_TRUE(snapshot(dir) == before) << args << ": the directory changed";
  EXPECT_TRUE(snapshot(study) == study_before) << args << ": the shared study changed";
  // an immutable file (31.D) would outlive the test's directory
  if (std::string(c.name).find("immutable") != std::string::npos) {
    EXPECT_EQ(std::system(("chattr -R -i " + dir.string() + " 2>/dev/null").c_str()), 0);
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string klass = std::string("I") + info.param.klass;
  for (char& ch : klass) ch = ch == '.' ? '_' : ch;
  return klass + "_" + info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
