#include "study/bandwidth_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "results/line_figure.h"
#include "scenario/scenario_loader.h"
#include "study/study_sweep.h"

namespace rg {
namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

struct Axis {
  const char* key;  // bandwidth.json / csv name
  const char* unit;
  const char* prefix;  // variant name prefix
  const std::vector<double>* values;
  double nominal;  // the scenario's own value (latency: 0 added)
};

Scenario variant_scenario(const Scenario& s, const std::string& axis, double v, double speed) {
  Scenario out = s;
  out.task.approach_speed = speed;
  if (axis == "controller_hz") out.rates.controller_hz = v;
  if (axis == "sensor_hz") out.rates.sensor_hz = v;
  if (axis == "latency_ms") {
    // sensing latency: the ToF rays and the fingertip force/contact sensors alike
    out.sensors.tof_latency += v * 1e-3;
    out.sensors.force_latency += v * 1e-3;
  }
  // through the key registry: a variant its own loader would refuse is never run or written
  char value[32];
  std::snprintf(value, sizeof value, "%g", v);
  check_loadable(out, axis.empty() ? "--approach-speeds " + g(speed)
                                   : "--" +
                                         std::string(axis == "controller_hz" ? "controller-rates"
                                                     : axis == "sensor_hz"   ? "sensor-rates"
                                                                             : "latencies") +
                                         " " + value);
  return out;
}

// per controller, per value of the loop-rate or latency axis (in order): area against approach
// speed
using SpeedLines = std::map<std::string, std::map<double, std::vector<std::pair<double, double>>>>;
SpeedLines speed_lines(const BandwidthReport& r, const std::string& axis) {
  SpeedLines lines;
  for (const BandwidthPoint& p : r.points) {
    if (p.axis != axis) continue;
    for (const ControllerSummary& c : p.summary.controllers) {
      lines[c.name][p.value].push_back({p.approach_speed, c.area_mm2});
    }
  }
  for (auto& [controller, by_line] : lines) {
    for (auto& [line, points] : by_line) std::sort(points.begin(), points.end());
  }
  return lines;
}

std::string line_name(const std::string& axis, double value) {
  return g(value) + (axis == "controller_hz" ? " Hz" : " ms");
}

nlohmann::ordered_json knees_json(const BandwidthReport& r) {
  nlohmann::ordered_json knees = nlohmann::ordered_json::object();
  for (const char* axis : {"controller_hz", "latency_ms"}) {
    for (const auto& [controller, by_line] : speed_lines(r, axis)) {
      for (const auto& [value, points] : by_line) {
        const double knee = knee_speed(points, 0.9);
        knees[axis][controller][line_name(axis, value)] =
            std::isfinite(knee) ? nlohmann::ordered_json(knee) : nlohmann::ordered_json();
      }
    }
  }
  return knees;
}

void add_speed_panels(const BandwidthReport& r, const Scenario& s, LineFigure& fig) {
  // one line colour per value of the axis, dark to light in the order the values come
  const std::vector<Rgb> shades = {{0.10, 0.10, 0.45}, {0.15, 0.40, 0.75}, {0.30, 0.65, 0.35},
                                   {0.85, 0.55, 0.10}, {0.80, 0.20, 0.20}, {0.50, 0.50, 0.50}};
  for (const char* axis : {"controller_hz", "latency_ms"}) {
    for (const auto& [controller, by_line] : speed_lines(r, axis)) {
      LinePanel panel;
      panel.title = controller + (axis == std::string("controller_hz") ? ", per loop rate"
                                                                       : ", per added latency");
      panel.x_label = "approach speed [m/s]";
      panel.log_x = true;
      panel.marker_x = s.task.approach_speed;
      panel.own_legend = true;
      std::size_t k = 0;
      for (const auto& [value, points] : by_line) {
        LineSeries series{line_name(axis, value), shades[k++ % shades.size()], {}};
        for (const auto& [speed, area] : points) series.points.push_back({speed, area});
        if (panel.x_ticks.empty()) {
          for (const auto& pt : points) panel.x_ticks.push_back(pt.first);
        }
        panel.series.push_back(series);
      }
      fig.panels.push_back(panel);
    }
  }
  fig.width_px = std::max(fig.width_px, 400 * static_cast<int>(fig.panels.size()));
}

void write_outputs(const BandwidthReport& r, const Scenario& s, const BandwidthOptions& o) {
  const std::string dir = o.grid.out_dir;
  std::ostringstream csv;
  csv << "axis,value,approach_speed_m_s,variant,controller,cells,successes,area_mm2\n";
  nlohmann::ordered_json json;
  json["scenario"] = o.grid.scenario_name;
  json["step_mm"] = s.grid.step * 1e3;
  json["nominal"] = {{"controller_hz", s.rates.controller_hz},
                     {"sensor_hz", s.rates.sensor_hz},
                     {"tof_latency_ms", s.sensors.tof_latency * 1e3},
                     {"force_latency_ms", s.sensors.force_latency * 1e3}};
  json["latency_applies_to"] = "sensors.tof_latency and sensors.force_latency";
  nlohmann::ordered_json axes = nlohmann::ordered_json::object();
  for (const BandwidthPoint& p : r.points) {
    nlohmann::ordered_json areas = nlohmann::ordered_json::object();
    for (const ControllerSummary& c : p.summary.controllers) {
      csv << p.axis << "," << g(p.value) << "," << g(p.approach_speed) << "," << p.variant << ","
          << c.name << "," << c.trials << "," << c.successes << "," << g(c.area_mm2) << "\n";
      areas[c.name] = c.area_mm2;
    }
    axes[p.axis].push_back({{"value", p.value},
                            {"approach_speed_m_s", p.approach_speed},
                            {"variant", p.variant},
                            {"area_mm2", areas}});
  }
  json["axes"] = axes;
  const bool crossed = o.approach_speed.size() > 1;
  if (crossed) json["knees"] = knees_json(r);
  write_file_atomically((std::filesystem::path(dir) / "bandwidth.csv").string(), csv.str());
  write_file_atomically((std::filesystem::path(dir) / "bandwidth.json").string(),
                        json.dump(2) + "\n");

  LineFigure fig;
  fig.title = "Success area against bandwidth (" + g(s.grid.step * 1e3) + " mm grid, " +
              o.grid.scenario_name + ")";
  fig.y_label = "success area [mm\u00b2]";
  const std::map<std::string, std::pair<std::string, bool>> labels = {
      {"controller_hz", {"reflex loop rate [Hz]", true}},
      {"sensor_hz", {"sensor rate [Hz]", true}},
      {"latency_ms", {"added sensing latency [ms]", false}}};
  for (const char* axis : {"controller_hz", "sensor_hz", "latency_ms"}) {
    LinePanel panel;
    panel.x_label = labels.at(axis).first;
    panel.log_x = labels.at(axis).second;
    panel.title = std::string(axis == std::string("controller_hz") ? "loop rate"
                              : axis == std::string("sensor_hz")   ? "sensor rate"
                                                                   : "latency");
    panel.marker_x = axis == std::string("controller_hz") ? s.rates.controller_hz
                     : axis == std::string("sensor_hz")   ? s.rates.sensor_hz
                                                          : 0.0;
    std::map<std::string, LineSeries> series;
    std::vector<std::string> order;
    for (const BandwidthPoint& p : r.points) {
      if (p.axis != axis || std::abs(p.approach_speed - s.task.approach_speed) > 1e-9) continue;
      panel.x_ticks.push_back(p.value);
      for (const ControllerSummary& c : p.summary.controllers) {
        if (!series.count(c.name)) {
          order.push_back(c.name);
          series[c.name] = {c.name, controller_line_colour(c.name), {}};
        }
        series[c.name].points.push_back({p.value, c.area_mm2});
      }
    }
    for (const auto& name : order) panel.series.push_back(series[name]);
    if (!panel.x_ticks.empty()) fig.panels.push_back(panel);
  }
  if (crossed) add_speed_panels(r, s, fig);
  write_line_figure(fig, dir, "bandwidth");
}

}  // namespace

BandwidthReport run_bandwidth_study(const Scenario& s, const BandwidthOptions& o) {
  check_sweep_dir(o.grid.out_dir, "--out", ResultsKind::kBandwidth);
  const std::vector<Axis> axes = {
      {"controller_hz", "Hz", "controller_", &o.controller_hz, s.rates.controller_hz},
      {"sensor_hz", "Hz", "sensor_", &o.sensor_hz, s.rates.sensor_hz},
      {"latency_ms", "ms", "latency_", &o.latency_ms, 0.0}};
  // every variant is built (and validated) before the first trial runs
  std::vector<double> speeds = o.approach_speed;
  if (speeds.empty()) speeds.push_back(s.task.approach_speed);
  std::sort(speeds.begin(), speeds.end());
  for (double v : speeds) {
    if (!std::isfinite(v) || v <= 0) {
      throw ConfigError("--approach-speeds " + g(v) + ": must be positive; fix: e.g. " +
                        "--approach-speeds 0.25,0.5,1");
    }
  }
  std::vector<SweepVariant> variants;
  const auto add_variant = [&](const std::string& name, const std::string& axis, double v,
                               double speed) {
    for (const auto& var : variants) {
      if (var.name == name) return;
    }
    variants.push_back({name, variant_scenario(s, axis, v, speed)});
  };
  struct Planned {
    std::string axis;
    double value;
    std::string variant;
    double speed;
  };
  std::vector<Planned> planned;
  for (const Axis& a : axes) {
    const std::string flag = a.key == std::string("controller_hz") ? "--controller-rates"
                             : a.key == std::string("sensor_hz")   ? "--sensor-rates"
                                                                   : "--latencies";
    if (a.values->empty()) throw ConfigError(flag + ": no value; fix: e.g. " + flag + " 100,300");
    for (double v : *a.values) {
      if (!std::isfinite(v) || v < 0 || (a.unit == std::string("Hz") && v <= 0)) {
        throw ConfigError(flag + " " + g(v) + ": must be " +
                          (a.unit == std::string("Hz") ? "positive" : "0 or more") +
                          "; fix: e.g. " + flag +
                          (a.unit == std::string("Hz") ? " 100,300" : " 0,10"));
      }
      for (double speed : speeds) {
        // at the scenario's own speed the plain names, so a one-axis study's points are shared
        const std::string prefix =
            std::abs(speed - s.task.approach_speed) < 1e-9 ? "" : "speed_" + g(speed) + "mps";
        const bool nominal = std::abs(v - a.nominal) < 1e-9;
        const std::string base = nominal ? "" : a.prefix + g(v) + a.unit;
        const std::string name = prefix.empty() ? (nominal ? "nominal" : base)
                                 : base.empty() ? prefix
                                                : prefix + "_" + base;
        add_variant(name, nominal ? "" : a.key, v, speed);
        planned.push_back({a.key, v, name, speed});
      }
    }
  }

  BandwidthReport report;
  const auto t0 = std::chrono::steady_clock::now();
  for (const SweepVariant& v : variants) {
    const GridStudyReport r = run_sweep_variant(v, o.grid);
    report.variants.emplace_back(v.name, r.summary);
    report.trials_run += r.trials_run;
    report.trials_resumed += r.trials_resumed;
    report.simulated_s += r.simulated_s;
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const Planned& p : planned) {
    for (const auto& [name, summary] : report.variants) {
      if (name == p.variant) {
        report.points.push_back({p.axis, p.value, p.variant, p.speed, summary});
      }
    }
  }
  write_outputs(report, s, o);
  return report;
}

double knee_speed(const std::vector<std::pair<double, double>>& speed_area, double fraction) {
  if (speed_area.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double keep = fraction * speed_area.front().second;
  double knee = speed_area.front().first;
  for (const auto& [speed, area] : speed_area) {
    if (area < keep) break;
    knee = speed;
  }
  return knee;
}

void print_bandwidth_table(std::FILE* out, const BandwidthReport& r) {
  std::fprintf(out, "%-14s %8s %6s  %-26s", "axis", "value", "m/s", "variant");
  if (!r.points.empty()) {
    for (const ControllerSummary& c : r.points[0].summary.controllers) {
      std::fprintf(out, " %12s", (c.name + " mm2").c_str());
    }
  }
  std::fprintf(out, "\n");
  for (const BandwidthPoint& p : r.points) {
    std::fprintf(out, "%-14s %8s %6s  %-26s", p.axis.c_str(), g(p.value).c_str(),
                 g(p.approach_speed).c_str(), p.variant.c_str());
    for (const ControllerSummary& c : p.summary.controllers) {
      std::fprintf(out, " %12.1f", c.area_mm2);
    }
    std::fprintf(out, "\n");
  }
}

}  // namespace rg
