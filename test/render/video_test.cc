// Videos of runs: the MP4 ffprobe sees, PNG frames, rendering that leaves the run unchanged, and
// the one-line error when no GL context can be made.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "render/video_recorder.h"
#include "results/trial_csv.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_backend.h"
#include "support/file_text.h"
#include "support/temp_dir.h"
#include "trial/grasp_run.h"

namespace rg {
namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

using rg::testing::slurp;

std::string temp_path(const std::string& suffix) {
  return rg::testing::test_root() + "/video_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix;
}

// `command` through the shell, its output captured
Result run_shell(const std::string& command) {
  const std::string out = temp_path(".out"), err = temp_path(".err");
  const int status = std::system((command + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

const std::string kScenario = std::string(RG_SOURCE_DIR) + "/scenarios/table_cup.yaml";

// A test's output file, removed first: an existing one is refused without --force (issue 31)
std::string fresh_file(const std::string& suffix) {
  const std::string path = temp_path(suffix);
  std::filesystem::remove(path);
  return path;
}

// "width,height,frames" of the first video stream
std::string probe(const std::string& mp4) {
  const Result r = run_shell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=width,height,nb_read_frames,codec_name -of csv=p=0 " +
      mp4);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out.substr(0, r.out.find('\n'));
}

int printed_frames(const std::string& out) {
  const auto at = out.find(": ");
  return at == std::string::npos ? -1 : std::atoi(out.c_str() + at + 2);
}

TEST(Video, RenderWritesAnMp4WithTheFramesAndSizeAsked) {
  const std::string mp4 = fresh_file(".mp4");
  const Result r =
      run_shell(std::string(RG_CLI_PATH) + " render --scenario " + kScenario +
                " --set task.time_limit=0.3 --width 160 --height 120 --fps 20 --out " + mp4);
  ASSERT_EQ(r.code, 0) << r.err;
  const int frames = printed_frames(r.out);
  EXPECT_NEAR(frames, 0.3 * 20, 1) << r.out;  // one frame per 1/20 s of simulated time
  EXPECT_EQ(probe(mp4), "h264,160,120," + std::to_string(frames));
  EXPECT_FALSE(rg::testing::temp_file_left(mp4));
}

TEST(Video, SlowMotionTakesFramesMoreOften) {
  const std::string mp4 = fresh_file(".mp4");
  const Result r = run_shell(
      std::string(RG_CLI_PATH) + " render --scenario " + kScenario +
      " --set task.time_limit=0.2 --width 96 --height 64 --fps 25 --slowmo 4 --camera front "
      "--no-overlay --out " +
      mp4);
  ASSERT_EQ(r.code, 0) << r.err;
  const int frames = printed_frames(r.out);
  EXPECT_NEAR(frames, 0.2 * 25 * 4, 1) << r.out;
  EXPECT_EQ(probe(mp4), "h264,96,64," + std::to_string(frames));
}

TEST(Video, FramesDirectoryHoldsColourDepthAndSegmentationPngs) {
  const std::string dir = temp_path("_frames");
  std::filesystem::remove_all(dir);
  const Result r =
      run_shell(std::string(RG_CLI_PATH) + " render --scenario " + kScenario +
                " --set task.time_limit=0.1 --width 64 --height 48 --fps 10 --frames " + dir +
                " --out " + fresh_file(".mp4"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* kind : {"color", "depth", "seg"}) {
    const std::string png = dir + "/frame_000000_" + std::string(kind) + ".png";
    const std::string bytes = slurp(png);
    ASSERT_GT(bytes.size(), 33u) << png;
    // IHDR: bit depth at byte 24, colour type at 25 (0 grey, 2 RGB)
    const bool depth = std::string(kind) == "depth";
    EXPECT_EQ(bytes[24], depth ? 16 : 8) << png;
    EXPECT_EQ(bytes[25], depth ? 0 : 2) << png;
  }
}

TEST(Video, RunWithVideoOption) {
  const std::string mp4 = fresh_file(".mp4");
  const Result r = run_shell(std::string(RG_CLI_PATH) + " run --scenario " + kScenario +
                             " --set task.time_limit=0.1 --video " + mp4);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string p = probe(mp4);
  EXPECT_EQ(p.substr(0, 14), "h264,1280,720,") << p;
}

TEST(Video, NoGlContextIsOneLineAndExitCode2) {
  for (const std::string env : {"MUJOCO_GL=nonsense ", ""}) {
    const std::string flag = env.empty() ? " --gl vulkan" : "";
    const Result r = run_shell(env + RG_CLI_PATH + " render --scenario " + kScenario + flag +
                               " --set task.time_limit=0.1 --out " + fresh_file(".mp4"));
    EXPECT_EQ(r.code, 2) << env << flag;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("osmesa|egl"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");  // fails before the run starts
  }
}

// The grasp trial's printed log and result, with or without a video attached.
std::string run_log(const Scenario& s, VideoRecorder* recorder, TrialResult& result) {
  std::FILE* log = std::tmpfile();
  result = run_grasp(s, log, [&](SimBackend& b) {
    if (recorder) recorder->attach(b);
  });
  std::rewind(log);
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), log)) > 0;) text.append(buf, n);
  std::fclose(log);
  return text;
}

TEST(Video, RenderingDoesNotChangeTheRun) {
  const Scenario s = load_scenario(kScenario, {"task.time_limit=2.5"});
  TrialResult plain, filmed;
  const std::string plain_log = run_log(s, nullptr, plain);
  VideoOptions o;
  o.out = temp_path(".mp4");
  o.width = 96;
  o.height = 64;
  o.fps = 10;
  VideoRecorder recorder(o);
  const std::string filmed_log = run_log(s, &recorder, filmed);
  recorder.finish();
  EXPECT_GE(recorder.frames(), 20);
  EXPECT_EQ(plain_log, filmed_log);
  EXPECT_EQ(format_trial_row(plain.record), format_trial_row(filmed.record));
  EXPECT_EQ(plain.simulated, filmed.simulated);
}

}  // namespace
}  // namespace rg
