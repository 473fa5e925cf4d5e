#pragma once
// The bandwidth study the paper could not run (issue 18): each controller's success area against
// the reflex loop rate (rates.controller_hz), the sensor rate (rates.sensor_hz) and an added
// sensing latency (on both sensors.tof_latency and sensors.force_latency), one axis at a time
// around the scenario's own point (the paper's 300 Hz, 200 Hz, 0 ms). Each point is a grid study
// in DIR/<variant> (study_sweep.h); the point shared by the axes runs once, as DIR/nominal.
// With approach speeds (task.approach_speed) every point of every axis runs at each of them
// (DIR/speed_<v>mps_<variant>; at the scenario's own speed the plain variant), and the figure
// shows area against approach speed, one line per loop rate and one per latency, a panel per
// controller; bandwidth.json gives each line's knee: the fastest speed that keeps 90 % of its
// slowest speed's area. Writes DIR/bandwidth.csv, DIR/bandwidth.json and DIR/bandwidth.{png,svg}.

#include <string>
#include <vector>

#include "results/study_summary.h"
#include "scenario/scenario.h"
#include "study/grid_study.h"

namespace rg {

struct BandwidthOptions {
  std::vector<double> controller_hz = {30, 100, 300, 1000};
  std::vector<double> sensor_hz = {50, 200, 1000};
  std::vector<double> latency_ms = {0, 10, 25, 50};  // added to the scenario's latencies
  std::vector<double> approach_speed;                // [m/s]; empty: the scenario's only
  GridStudyOptions grid;  // controllers, jobs, progress; out_dir is the study's
};

struct BandwidthPoint {
  std::string axis;             // controller_hz | sensor_hz | latency_ms
  double value = 0.0;           // on that axis
  std::string variant;          // its sub-directory
  double approach_speed = 0.0;  // [m/s] task.approach_speed of the point
  StudySummary summary;
};

// The fastest of `speeds` (ascending) whose area is at least `fraction` of the slowest one's,
// with every slower speed's too (the line has not dropped below it and come back); NaN for no
// points.
double knee_speed(const std::vector<std::pair<double, double>>& speed_area, double fraction);

struct BandwidthReport {
  std::vector<std::pair<std::string, StudySummary>> variants;  // in run order
  std::vector<BandwidthPoint> points;                          // axis by axis, value by value
  int trials_run = 0, trials_resumed = 0;
  double wall_s = 0.0, simulated_s = 0.0;
};

// Throws ConfigError (nothing run or written) for an empty axis, a rate the physics step cannot
// run, a negative latency or a --out that holds a plain grid study.
BandwidthReport run_bandwidth_study(const Scenario& scenario, const BandwidthOptions& options);

void print_bandwidth_table(std::FILE* out, const BandwidthReport& report);

}  // namespace rg
