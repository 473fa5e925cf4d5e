#pragma once
// The bandwidth study the paper could not run (issue 18): each controller's success area against
// the reflex loop rate (rates.controller_hz), the sensor rate (rates.sensor_hz) and an added
// sensing latency (on both sensors.tof_latency and sensors.force_latency), one axis at a time
// around the scenario's own point (the paper's 300 Hz, 200 Hz, 0 ms). Each point is a grid study
// in DIR/<variant> (study_sweep.h); the point shared by the axes runs once, as DIR/nominal.
// Writes DIR/bandwidth.csv, DIR/bandwidth.json and DIR/bandwidth.{png,svg}.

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
  GridStudyOptions grid;  // controllers, jobs, progress; out_dir is the study's
};

struct BandwidthPoint {
  std::string axis;     // controller_hz | sensor_hz | latency_ms
  double value = 0.0;   // on that axis
  std::string variant;  // its sub-directory
  StudySummary summary;
};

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
