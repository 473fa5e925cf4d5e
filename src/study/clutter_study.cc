#include "study/clutter_study.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "control/arm_ik.h"
#include "control/grasp_controller_config.h"
#include "control/platform_geometry.h"
#include "core/atomic_file.h"
#include "core/dir_lock.h"
#include "core/error.h"
#include "core/output_path.h"
#include "render/controller_overlay.h"
#include "render/png_writer.h"
#include "render/video_recorder.h"
#include "results/model_files_json.h"
#include "results/progress_bar.h"
#include "results/results_dir.h"
#include "scenario/scenario_loader.h"
#include "study/clutter_scene.h"

namespace rg {
namespace {

// Table II of the paper (117 attempts with the full reflex controller)
struct PaperRow {
  const char* object;
  int trials, successes;
};
constexpr PaperRow kPaper[] = {
    {"apple", 26, 25}, {"coffee", 25, 24}, {"cup", 26, 24}, {"can", 24, 22}, {"bowl", 16, 11}};
constexpr double kPaperTime = 7.1, kPaperPick = 4.5, kPaperPlace = 2.6;

// the planner's picture with its detection boxes: the chosen one green, the others yellow
void write_picture_png(const std::string& path, const RgbdFrame& frame,
                       const std::vector<Detection>& detections, int chosen) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  std::vector<std::uint8_t> rgb = frame.rgb;
  for (int i = 0; i < static_cast<int>(detections.size()); ++i) {
    const PixelBox& b = detections[i].box;
    const std::uint8_t colour[3] = {static_cast<std::uint8_t>(i == chosen ? 0 : 255), 255, 0};
    auto dot = [&](int u, int v) {
      if (u < 0 || v < 0 || u >= w || v >= h) return;
      for (int c = 0; c < 3; ++c) rgb[3 * (v * w + u) + c] = colour[c];
    };
    for (int u = b.u0; u <= b.u1; ++u) {
      dot(u, b.v0);
      dot(u, b.v1);
    }
    for (int v = b.v0; v <= b.v1; ++v) {
      dot(b.u0, v);
      dot(b.u1, v);
    }
  }
  write_png_rgb8(path, w, h, rgb.data());
}

std::string fmt(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

void write_summary(const std::string& path, const ClutterSummary& s, const std::string& scenario,
                   int requested, const std::vector<ModelFileEntry>& model_files) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["controller"] = s.controller;
  j["attempts_requested"] = requested;
  j["attempts"] = s.attempts;
  j["successes"] = s.successes;
  j["success_rate"] = s.attempts ? static_cast<double>(s.successes) / s.attempts : 0.0;
  j["mean_time_s"] = s.mean_time;
  j["mean_pick_s"] = s.mean_pick;
  j["mean_place_s"] = s.mean_place;
  j["mean_target_error_m"] = s.mean_target_error;
  for (const auto& [name, t] : s.per_object) {
    j["per_object"][name] = {
        {"attempts", t.attempts},
        {"successes", t.successes},
        {"rate", t.attempts ? static_cast<double>(t.successes) / t.attempts : 0.0}};
  }
  for (const auto& [name, n] : s.outcomes) j["outcomes"][name] = n;
  j["scene_ends"] = s.scene_ends;
  j["counted"] = {{"arm_plans_unreachable", s.arm_plans_unreachable},
                  {"arm_ik_held_ticks", s.arm_ik_held},
                  {"home_joint_moves", s.home_joint_moves},
                  {"retries", s.retries},
                  {"objects_given_up", s.gave_up},
                  {"arm_pixels_in_detection_boxes", s.arm_pixels_in_boxes},
                  {"aims_at_an_unseen_object", s.aim_assumed},
                  {"aims_at_a_limited_circle", s.aim_circle_limited},
                  {"carries_struck", s.carries_struck}};
  nlohmann::ordered_json paper;
  paper["attempts"] = 117;
  paper["successes"] = 106;
  paper["success_rate"] = 106.0 / 117.0;
  paper["mean_time_s"] = kPaperTime;
  paper["mean_pick_s"] = kPaperPick;
  paper["mean_place_s"] = kPaperPlace;
  for (const PaperRow& r : kPaper) {
    paper["per_object"][r.object] = {{"attempts", r.trials}, {"successes", r.successes}};
  }
  j["paper"] = paper;
  j["speed"] = {{"simulated_s", s.simulated}, {"wall_s", s.wall}};
  j["model_files"] = model_files_to_json(model_files);
  write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace

const char* const kClutterCsvHeader =
    "scene,attempt,object,label,strategy,detections,target_x,target_y,target_z,true_x,true_y,"
    "true_z,target_error_mm,outcome,success,pick_s,place_s,regrasps,trigger,fault,"
    "approach_yaw_deg,approach_distance_m,transit,retry,regrasp_kinds,trigger_hits,arm_plans_"
    "unreachable,"
    "arm_ik_held,return_held,return_joint_space,arm_pixels_in_boxes,object_end,gave_up,aim_assumed,"
    "aim_circle_limited,carry_struck";

std::string clutter_csv_row(const ClutterAttempt& a) {
  std::ostringstream r;
  r << a.episode << ',' << a.attempt << ',' << a.object << ',' << a.label << ',' << a.strategy
    << ',' << a.detections;
  for (double v : a.target) r << ',' << fmt(v);
  for (double v : a.truth) r << ',' << fmt(v);
  r << ',' << (a.target_error >= 0 ? fmt(a.target_error * 1e3, 1) : "") << ','
    << to_string(a.outcome) << ',' << (a.success ? 1 : 0) << ','
    << (a.pick_time >= 0 ? fmt(a.pick_time, 3) : "") << ','
    << (a.place_time >= 0 ? fmt(a.place_time, 3) : "") << ',' << a.regrasps << ',' << a.trigger
    << ',' << a.fault << ',' << fmt(a.approach_yaw * 180.0 / M_PI, 1) << ','
    << fmt(a.approach_distance, 3) << ',' << a.transit << ',' << a.retry << ',' << a.regrasp_kinds
    << ',' << a.trigger_hits << ',' << a.arm_plans_unreachable << ',' << a.arm_ik_held << ','
    << a.return_held << ',' << (a.return_joint_space ? 1 : 0) << ',' << a.arm_pixels_in_boxes << ','
    << a.object_end << ',' << (a.gave_up ? 1 : 0) << ',' << a.aim_assumed << ','
    << a.aim_circle_limited << ',' << (a.carry_struck.empty() ? "none" : a.carry_struck);
  return r.str();
}

ClutterSummary summarize_clutter(const std::vector<ClutterAttempt>& attempts) {
  ClutterSummary s;
  double time = 0, pick = 0, place = 0, error = 0;
  int timed = 0, located = 0;
  for (const ClutterAttempt& a : attempts) {
    ++s.attempts;
    s.successes += a.success;
    ClutterTally& t = s.per_object[a.object];
    ++t.attempts;
    t.successes += a.success;
    ++s.outcomes[to_string(a.outcome)];
    s.arm_plans_unreachable += a.arm_plans_unreachable;
    s.arm_ik_held += a.arm_ik_held + a.return_held;
    s.home_joint_moves += a.return_joint_space;
    s.retries += a.retry > 0;
    s.gave_up += a.gave_up;
    s.aim_assumed += a.aim_assumed;
    s.aim_circle_limited += a.aim_circle_limited;
    s.carries_struck += !a.carry_struck.empty();
    if (a.target_error >= 0) {
      error += a.target_error;
      ++located;
    }
    if (a.success && a.pick_time >= 0 && a.place_time >= 0) {
      pick += a.pick_time;
      place += a.place_time;
      time += a.pick_time + a.place_time;
      ++timed;
    }
  }
  if (timed) {
    s.mean_time = time / timed;
    s.mean_pick = pick / timed;
    s.mean_place = place / timed;
  }
  if (located) s.mean_target_error = error / located;
  return s;
}

namespace {

// Everything that can refuse the run, before anything is written: a refused run leaves --out as
// it was.
void check_clutter_inputs(const mjModel* model, const Scenario& s, const ClutterStudyOptions& o) {
  // a bad camera or pool fails here, before any thread starts
  ClutterScene check(model, s.clutter, s.scene.surface_z);
  if (mj_name2id(model, mjOBJ_CAMERA, s.clutter.camera.c_str()) < 0) {
    throw ConfigError("clutter.camera: the model has no camera '" + s.clutter.camera +
                      "'; name one of the scene's cameras (models/scenes/shelf.xml: d435i)");
  }
  check_output_dir(o.out_dir, "--out");
  check_results_kind(o.out_dir, ResultsKind::kClutter, "--out");
  if (!o.video_dir.empty()) check_plain_output_dir(o.video_dir, "--video", {o.out_dir});
  std::error_code ec;
  if (std::filesystem::is_directory(o.out_dir, ec)) lock_results_dir(o.out_dir, "--out");
  // a clutter run does not resume: the attempts of an earlier run are never overwritten
  const std::filesystem::path old_csv = std::filesystem::path(o.out_dir) / "trials.csv";
  if (std::filesystem::exists(std::filesystem::symlink_status(old_csv, ec)) &&
      (!std::filesystem::is_regular_file(std::filesystem::symlink_status(old_csv, ec)) ||
       std::filesystem::file_size(old_csv, ec) > 0)) {
    throw ConfigError("--out " + o.out_dir +
                      ": holds the attempts of an earlier clutter run (trials.csv), which a new " +
                      "run would replace; fix: give a new directory or delete that one");
  }
  for (const char* name : {"scenario.yaml", "summary.json"}) {
    const std::filesystem::path p = std::filesystem::path(o.out_dir) / name;
    const auto st = std::filesystem::symlink_status(p, ec);
    if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
      throw ConfigError(p.string() + ": not a regular file; fix: remove it or use another --out");
    }
  }
  if (!solve_arm_ik_horizontal(PlatformGeometry{}.arm, Eigen::Vector3d(s.arm.home_palm.data()),
                               s.arm.home_yaw)
           .success) {
    throw ConfigError(
        "arm.home_palm: no IK solution for the home pose; fix: choose a reachable "
        "palm position");
  }
  const std::filesystem::path old_yaml = std::filesystem::path(o.out_dir) / "scenario.yaml";
  if (std::filesystem::exists(old_yaml)) {
    std::ifstream in(old_yaml);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str() != scenario_to_yaml(s)) {
      throw ConfigError(old_yaml.string() +
                        ": this directory holds the results of a different scenario; fix: use "
                        "another --out or delete the directory");
    }
  }
}

// The output directories, DIR/scenario.yaml and DIR/trials.csv with its header (returned open).
std::ofstream open_clutter_output(const Scenario& s, const ClutterStudyOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) throw IoError("--out " + o.out_dir + ": cannot create the directory: " + ec.message());
  lock_results_dir(o.out_dir, "--out");  // before its first file (a no-op when locked above)
  if (std::filesystem::exists(std::filesystem::path(o.out_dir) / "trials.csv", ec) &&
      std::filesystem::file_size(std::filesystem::path(o.out_dir) / "trials.csv", ec) > 0) {
    throw ConfigError("--out " + o.out_dir + ": another run wrote trials.csv here while this " +
                      "one prepared; fix: give a new directory");
  }
  if (!o.video_dir.empty()) {
    std::filesystem::create_directories(o.video_dir, ec);
    if (ec) throw ConfigError("--video " + o.video_dir + ": cannot create the directory");
  }
  write_file_atomically(o.out_dir + "/scenario.yaml", scenario_to_yaml(s));
  std::ofstream csv(o.out_dir + "/trials.csv");
  if (!csv) throw IoError("--out " + o.out_dir + ": cannot write trials.csv");
  csv << kClutterCsvHeader << "\n" << std::flush;
  return csv;
}

// --video: the hooks that film scene `scene`'s first video_attempts attempts and save the
// planner's pictures; `recorder` holds the attempt's video while it runs.
void add_video_hooks(const Scenario& s, const ClutterStudyOptions& o, int scene,
                     std::unique_ptr<VideoRecorder>& recorder, ClutterHooks& hooks) {
  hooks.begin = [&s, &o, &recorder, scene](int attempt, SimBackend& backend,
                                           const GraspStatus& status) {
    if (o.video_attempts >= 0 && attempt >= o.video_attempts) return;
    VideoOptions v;
    char name[64];
    std::snprintf(name, sizeof(name), "/attempt_%03d_%02d.mp4", scene, attempt);
    v.out = o.video_dir + name;
    v.gl = o.gl;
    v.view.camera = "front";  // models/scenes/shelf.xml: robot, shelf and bin in view
    v.tof_max_range = s.sensors.tof_max_range;
    recorder = std::make_unique<VideoRecorder>(v, overlay_from(status));
    recorder->attach(backend);
  };
  hooks.picture = [&o, scene](int attempt, const RgbdFrame& frame,
                              const std::vector<Detection>& detections, int chosen) {
    if (o.video_attempts >= 0 && attempt >= o.video_attempts) return;
    char name[64];
    std::snprintf(name, sizeof(name), "/picture_%03d_%02d.png", scene, attempt);
    write_picture_png(o.video_dir + name, frame, detections, chosen);
  };
  hooks.end = [&recorder](int, SimBackend& backend) {
    if (!recorder) return;
    backend.set_observer(0.0, {});
    recorder->finish();
    recorder.reset();
  };
}

// Collects the scenes as the threads finish them and writes their rows to trials.csv in scene
// order, each scene's as soon as it and every earlier one are done. Thread-safe.
class SceneRows {
 public:
  SceneRows(int scenes, std::ofstream& csv)
      : results_(scenes), finished_(scenes, false), csv_(csv) {}

  void finish(int scene, ClutterEpisode episode) {
    std::lock_guard<std::mutex> lock(mutex_);
    results_[scene] = std::move(episode);
    finished_[scene] = true;
    while (next_to_write_ < static_cast<int>(results_.size()) && finished_[next_to_write_]) {
      for (const ClutterAttempt& a : results_[next_to_write_].attempts) {
        csv_ << clutter_csv_row(a) << "\n";
      }
      csv_ << std::flush;
      failed_ = failed_ || !csv_;  // reported on the calling thread (a worker must not throw)
      ++next_to_write_;
    }
  }
  std::vector<ClutterEpisode> take() { return std::move(results_); }
  bool failed() const { return failed_; }

 private:
  std::vector<ClutterEpisode> results_;
  std::vector<bool> finished_;
  std::ofstream& csv_;
  std::mutex mutex_;
  int next_to_write_ = 0;
  bool failed_ = false;
};

// The scenes of `total` attempts on o.jobs threads; an episode that throws ends its scene with
// the error (in ClutterEpisode::end), the others go on.
std::vector<ClutterEpisode> run_scenes(const mjModel* model, const Scenario& s, ControllerKind kind,
                                       GlBackend gl, const ClutterStudyOptions& o, int total,
                                       std::ofstream& csv) {
  const int per_scene = s.clutter.episode_attempts;
  const int scenes = (total + per_scene - 1) / per_scene;
  ProgressBar progress(total, "clutter", 0, stderr,
                       o.progress ? ProgressBar::Mode::kAuto : ProgressBar::Mode::kSilent);
  SceneRows rows(scenes, csv);
  std::atomic<int> next_scene{0};
  auto worker = [&] {
    for (int e; (e = next_scene.fetch_add(1)) < scenes;) {
      const int attempts = std::min(per_scene, total - e * per_scene);
      ClutterHooks hooks;
      std::unique_ptr<VideoRecorder> recorder;
      if (!o.video_dir.empty()) add_video_hooks(s, o, e, recorder, hooks);
      hooks.done = [&](const ClutterAttempt& a) {
        progress.advance(1, std::string(a.object) + " " + to_string(a.outcome));
      };
      ClutterEpisode episode;
      try {
        episode = run_clutter_episode(model, s, kind, e, attempts, gl, hooks);
      } catch (const std::exception& ex) {
        episode.end = std::string("error: ") + ex.what();
      }
      // the attempts an ended scene did not run still move the bar
      progress.advance(attempts - static_cast<int>(episode.attempts.size()));
      rows.finish(e, std::move(episode));
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, std::min(o.jobs, scenes)); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.finish();
  if (rows.failed()) {
    throw IoError("--out " + o.out_dir + "/trials.csv: a write failed (disk full or removed?); " +
                  "fix: free space and run again into a new directory");
  }
  return rows.take();
}

// The study's numbers over every scene's attempts, in scene order.
ClutterSummary summarize_scenes(const std::vector<ClutterEpisode>& scenes,
                                const std::string& controller) {
  std::vector<ClutterAttempt> all;
  double simulated = 0;
  int arm_pixels = 0;
  std::vector<std::string> ends;
  for (int e = 0; e < static_cast<int>(scenes.size()); ++e) {
    all.insert(all.end(), scenes[e].attempts.begin(), scenes[e].attempts.end());
    simulated += scenes[e].simulated;
    arm_pixels += scenes[e].arm_pixels_in_boxes;
    if (!scenes[e].end.empty()) ends.push_back("scene " + std::to_string(e) + ": " + scenes[e].end);
  }
  ClutterSummary summary = summarize_clutter(all);
  summary.controller = controller;
  summary.scene_ends = ends;
  summary.arm_pixels_in_boxes = arm_pixels;
  summary.simulated = simulated;
  return summary;
}

}  // namespace

ClutterSummary run_clutter_study(const Scenario& s, const ClutterStudyOptions& o) {
  const ControllerKind kind = controller_kind(s.controller.kind);
  const int total = o.attempts >= 0 ? o.attempts : s.clutter.attempts;
  const GlBackend gl = select_gl_backend(o.gl);
  std::vector<ModelFileEntry> model_files;
  const ModelPtr model = build_clutter_model(s, &model_files);
  check_clutter_inputs(model.get(), s, o);
  std::ofstream csv = open_clutter_output(s, o);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ClutterEpisode> scenes = run_scenes(model.get(), s, kind, gl, o, total, csv);
  ClutterSummary summary = summarize_scenes(scenes, s.controller.kind);
  summary.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_summary(o.out_dir + "/summary.json", summary, o.scenario_name, total, model_files);
  return summary;
}

void print_clutter_table(std::FILE* out, const ClutterSummary& s) {
  std::fprintf(out, "Table II: clutter clearing, %s controller (ours | paper)\n",
               s.controller.c_str());
  std::fprintf(out, "  %-8s %8s %9s %7s   | %6s %9s %7s\n", "object", "trials", "successes", "rate",
               "trials", "successes", "rate");
  auto rate = [](int n, int k) { return n ? 100.0 * k / n : 0.0; };
  for (const PaperRow& p : kPaper) {
    const auto it = s.per_object.find(p.object);
    const ClutterTally t = it == s.per_object.end() ? ClutterTally{} : it->second;
    std::fprintf(out, "  %-8s %8d %9d %6.1f%%   | %6d %9d %6.1f%%\n", p.object, t.attempts,
                 t.successes, rate(t.attempts, t.successes), p.trials, p.successes,
                 rate(p.trials, p.successes));
  }
  const auto none = s.per_object.find("none");
  if (none != s.per_object.end()) {
    std::fprintf(out, "  %-8s %8d %9d %7s   |\n", "false+", none->second.attempts, 0, "");
  }
  std::fprintf(out, "  %-8s %8d %9d %6.1f%%   | %6d %9d %6.1f%%\n", "total", s.attempts,
               s.successes, rate(s.attempts, s.successes), 117, 106, rate(117, 106));
  std::fprintf(out,
               "  time per grasp (target -> release, successes): %.1f s = %.1f s pick + %.1f s "
               "place | paper %.1f s = %.1f + %.1f\n",
               s.mean_time, s.mean_pick, s.mean_place, kPaperTime, kPaperPick, kPaperPlace);
  std::fprintf(out, "  mean target error (horizontal, vs the true centre): %.1f mm\n",
               s.mean_target_error * 1e3);
  std::fprintf(
      out,
      "  counted: %d arm paths not reachable, %d ticks the arm held its target, %d moves "
      "home in joint space, %d retries with a turned approach, %d objects given up, %d "
      "arm pixels in detection boxes, %d aims at an object the inward rays had not seen, %d "
      "aims at a seen circle that had to be limited, %d carried objects that struck the scene\n",
      s.arm_plans_unreachable, s.arm_ik_held, s.home_joint_moves, s.retries, s.gave_up,
      s.arm_pixels_in_boxes, s.aim_assumed, s.aim_circle_limited, s.carries_struck);
  for (const std::string& e : s.scene_ends) std::fprintf(out, "  %s\n", e.c_str());
}

}  // namespace rg
