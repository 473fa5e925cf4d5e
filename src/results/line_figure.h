#pragma once
// A figure of line plots side by side (one panel per swept quantity), one line per series with
// optional error bars, e.g. success area against loop rate, one line per controller. Written as
// DIR/<stem>.png and .svg (figure_file.h).

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "results/grid_figure.h"

namespace rg {

struct LinePoint {
  double x = 0.0, y = 0.0;
  // error bar; NaN: none
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

struct LineSeries {
  std::string name;
  Rgb colour;
  std::vector<LinePoint> points;  // drawn in order
};

struct LinePanel {
  std::string title, x_label;
  bool log_x = false;
  std::vector<double> x_ticks;  // labelled ticks (the swept values)
  // a vertical dashed line marking the reference value (the paper's); NaN: none
  double marker_x = std::numeric_limits<double>::quiet_NaN();
  std::vector<LineSeries> series;
  // its own legend in its corner (its series differ from the first panel's, whose legend the
  // figure draws below)
  bool own_legend = false;
};

struct LineFigure {
  std::string title, y_label;
  std::vector<LinePanel> panels;
  int width_px = 1500, height_px = 520;
};

// Darker than the grid figure's cell colours, so lines read on white.
Rgb controller_line_colour(const std::string& controller);

void write_line_figure(const LineFigure& figure, const std::string& dir, const std::string& stem);

}  // namespace rg
