#pragma once
// The clutter-clearing study of Sec. V-B and Table II: `attempts` grasp attempts on seeded
// cluttered shelves, split into scenes of clutter.episode_attempts that run on `jobs` threads
// (each scene has its own seed, so results do not depend on --jobs). Writes DIR/trials.csv (one
// row per attempt, in scene order, each scene's rows as soon as it and every earlier one are
// done), DIR/summary.json (docs/design.md, "Results") and DIR/scenario.yaml.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "study/clutter_episode.h"

namespace rg {

struct ClutterStudyOptions {
  std::string scenario_name;
  int attempts = -1;  // -1: clutter.attempts
  int jobs = 1;
  std::string out_dir;
  bool progress = true;
  std::string gl;           // --gl; empty: $MUJOCO_GL, else osmesa
  std::string video_dir;    // if set: DIR/attempt_<scene>_<attempt>.mp4
  int video_attempts = -1;  // per scene, the first K attempts get a video; -1: all
};

struct ClutterTally {
  int attempts = 0;
  int successes = 0;
};

struct ClutterSummary {
  std::string controller;
  int attempts = 0;
  int successes = 0;
  double mean_time = 0.0;                          // [s] target -> release, over the successes
  double mean_pick = 0.0;                          // [s]
  double mean_place = 0.0;                         // [s]
  double mean_target_error = 0.0;                  // [m] over attempts on a real object
  std::map<std::string, ClutterTally> per_object;  // by true class ("none": false positives)
  std::map<std::string, int> outcomes;
  std::vector<std::string> scene_ends;  // why scenes ended early
  // what the attempts met on the way (each counted, never silent): arm paths not reachable,
  // controller ticks that held the arm, joint-space moves home, retries with a turned approach,
  // objects given up, and robot pixels in detection boxes over every picture
  int arm_plans_unreachable = 0;
  int arm_ik_held = 0;
  int aim_assumed = 0;
  int aim_circle_limited = 0;
  int home_joint_moves = 0;  // moves home in joint space: no Cartesian path was reachable
  int carries_struck = 0;    // lifted targets that struck the scene or a neighbour (carry_struck)
  int retries = 0;
  int gave_up = 0;
  int arm_pixels_in_boxes = 0;
  double simulated = 0.0;  // [s]
  double wall = 0.0;       // [s]
};

ClutterSummary summarize_clutter(const std::vector<ClutterAttempt>& attempts);

ClutterSummary run_clutter_study(const Scenario& scenario, const ClutterStudyOptions& options);

// Table II, ours beside the paper's.
void print_clutter_table(std::FILE* out, const ClutterSummary& summary);

// trials.csv: header and one row.
extern const char* const kClutterCsvHeader;
std::string clutter_csv_row(const ClutterAttempt& a);

}  // namespace rg
