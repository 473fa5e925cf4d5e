#include "results/line_figure.h"

#include <algorithm>
#include <cstdio>

#include "control/controller_table.h"
#include "results/figure_file.h"
#include "results/figure_text.h"

namespace rg {
namespace {

constexpr double kPlotTop = 70.0, kPlotBottom = 95.0, kPlotLeft = 78.0, kPlotRight = 22.0;

std::string number(double v) { return format_number("%g", v); }

// a "nice" step for about `n` ticks over [0, hi]
double nice_step(double hi, int n) {
  const double raw = hi / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10 * mag;
}

void draw(cairo_t* cr, const LineFigure& f) {
  // one y scale for every panel, from 0, so the panels compare
  double y_max = 0.0;
  for (const auto& p : f.panels) {
    for (const auto& s : p.series) {
      for (const auto& pt : s.points) {
        y_max = std::max(y_max, std::isfinite(pt.hi) ? std::max(pt.y, pt.hi) : pt.y);
      }
    }
  }
  if (y_max <= 0) y_max = 1.0;
  const double y_step = nice_step(y_max * 1.05, 5);
  y_max = std::ceil(y_max * 1.05 / y_step) * y_step;

  cairo_set_source_rgb(cr, 0, 0, 0);
  figure_font(cr, 18, true);
  text_at(cr, f.width_px / 2.0, 28, f.title, 0.5);

  const int n = std::max<int>(1, static_cast<int>(f.panels.size()));
  const double pw = static_cast<double>(f.width_px) / n;
  const double h = f.height_px - kPlotTop - kPlotBottom;
  for (int k = 0; k < n && k < static_cast<int>(f.panels.size()); ++k) {
    const LinePanel& p = f.panels[k];
    const double x0 = k * pw + kPlotLeft, w = pw - kPlotLeft - kPlotRight, y0 = kPlotTop;
    double lo = 1e300, hi = -1e300;
    for (double t : p.x_ticks) lo = std::min(lo, t), hi = std::max(hi, t);
    for (const auto& s : p.series) {
      for (const auto& pt : s.points) lo = std::min(lo, pt.x), hi = std::max(hi, pt.x);
    }
    if (!(hi > lo)) hi = lo + 1;
    auto fx = [&](double x) {
      const double t = p.log_x ? (std::log(x) - std::log(lo)) / (std::log(hi) - std::log(lo))
                               : (x - lo) / (hi - lo);
      return x0 + 0.06 * w + t * 0.88 * w;
    };
    auto fy = [&](double y) { return y0 + h - y / y_max * h; };

    // frame, y grid and labels
    cairo_set_line_width(cr, 1.0);
    for (double y = 0; y <= y_max + 1e-9; y += y_step) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_move_to(cr, x0, fy(y));
      cairo_line_to(cr, x0 + w, fy(y));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      figure_font(cr, 11, false);
      text_at(cr, x0 - 6, fy(y) + 4, number(y), 1.0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, x0, y0, w, h);
    cairo_stroke(cr);
    figure_font(cr, 11, false);
    for (double t : p.x_ticks) {
      cairo_move_to(cr, fx(t), y0 + h);
      cairo_line_to(cr, fx(t), y0 + h + 5);
      cairo_stroke(cr);
      text_at(cr, fx(t), y0 + h + 18, number(t), 0.5);
    }
    figure_font(cr, 13, false);
    text_at(cr, x0 + w / 2, y0 + h + 38, p.x_label, 0.5);
    figure_font(cr, 14, true);
    text_at(cr, x0 + w / 2, y0 - 12, p.title, 0.5);
    if (k == 0) {
      cairo_save(cr);
      figure_font(cr, 13, false);
      cairo_translate(cr, 18, y0 + h / 2);
      cairo_rotate(cr, -M_PI / 2);
      text_at(cr, 0, 0, f.y_label, 0.5);
      cairo_restore(cr);
    }
    if (std::isfinite(p.marker_x)) {
      const double dashes[] = {5.0, 4.0};
      cairo_set_dash(cr, dashes, 2, 0);
      cairo_set_source_rgb(cr, 0.85, 0.10, 0.10);
      cairo_move_to(cr, fx(p.marker_x), y0);
      cairo_line_to(cr, fx(p.marker_x), y0 + h);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    for (const auto& s : p.series) {
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      cairo_set_line_width(cr, 2.2);
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const auto& pt = s.points[i];
        if (i == 0)
          cairo_move_to(cr, fx(pt.x), fy(pt.y));
        else
          cairo_line_to(cr, fx(pt.x), fy(pt.y));
      }
      cairo_stroke(cr);
      cairo_set_line_width(cr, 1.2);
      for (const auto& pt : s.points) {
        cairo_arc(cr, fx(pt.x), fy(pt.y), 3.5, 0, 2 * M_PI);
        cairo_fill(cr);
        if (std::isfinite(pt.lo) && std::isfinite(pt.hi)) {
          cairo_move_to(cr, fx(pt.x), fy(pt.lo));
          cairo_line_to(cr, fx(pt.x), fy(pt.hi));
          cairo_stroke(cr);
        }
      }
    }
    if (p.own_legend) {
      figure_font(cr, 11, false);
      for (std::size_t i = 0; i < p.series.size(); ++i) {
        const LineSeries& s = p.series[i];
        const double ly = y0 + h - 12 - 15.0 * (p.series.size() - 1 - i);
        cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
        cairo_set_line_width(cr, 2.2);
        cairo_move_to(cr, x0 + 10, ly - 4);
        cairo_line_to(cr, x0 + 30, ly - 4);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text_at(cr, x0 + 35, ly, s.name, 0.0);
      }
    }
  }
  // legend: the series of the first panel
  if (!f.panels.empty()) {
    double x = kPlotLeft;
    const double y = f.height_px - 22;
    figure_font(cr, 13, false);
    for (const auto& s : f.panels[0].series) {
      cairo_set_source_rgb(cr, s.colour.r, s.colour.g, s.colour.b);
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, x, y - 4);
      cairo_line_to(cr, x + 28, y - 4);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text_at(cr, x + 34, y, s.name, 0.0);
      cairo_text_extents_t ext;
      cairo_text_extents(cr, s.name.c_str(), &ext);
      x += 34 + ext.x_advance + 30;
    }
    bool marker = false;
    for (const auto& p : f.panels) marker = marker || std::isfinite(p.marker_x);
    if (marker) {
      const double dashes[] = {5.0, 4.0};
      cairo_set_dash(cr, dashes, 2, 0);
      cairo_set_source_rgb(cr, 0.85, 0.10, 0.10);
      cairo_set_line_width(cr, 1.0);
      cairo_move_to(cr, x, y - 4);
      cairo_line_to(cr, x + 28, y - 4);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text_at(cr, x + 34, y, "the paper's platform", 0.0);
    }
  }
}

}  // namespace

Rgb controller_line_colour(const std::string& controller) {
  if (const ControllerSpec* c = find_controller(controller)) return rgb_of(c->line_colour);
  return {0.90, 0.55, 0.10};  // a controller the table does not have
}

void write_line_figure(const LineFigure& figure, const std::string& dir, const std::string& stem) {
  write_figure_files(dir, stem, figure.width_px, figure.height_px,
                     [&](cairo_t* cr) { draw(cr, figure); });
}

}  // namespace rg
