#include "study/probability_figure.h"

#include <cstdio>

#include "control/platform_geometry.h"
#include "results/figure_file.h"
#include "results/figure_text.h"
#include "results/grid_figure.h"

namespace rg {
namespace {

Rgb shade(double p) {
  const Rgb g = kFullExtraColour;
  return {1 + (g.r - 1) * p, 1 + (g.g - 1) * p, 1 + (g.b - 1) * p};
}

}  // namespace

void write_probability_figure(const ProbabilityReport& r, const Scenario& s,
                              const std::string& dir) {
  // the grid figure's layout, from a summary that names the controllers
  StudySummary layout_summary;
  layout_summary.info = r.info;
  for (const auto& c : r.controllers) {
    ControllerSummary named;
    named.name = c.name;
    layout_summary.controllers.push_back(named);
  }
  GridFigureOptions options;
  const double depth_mm = s.task.grasp_depth * 1e3;
  const double base_mm = PlatformGeometry{}.finger.base_half_spacing * 1e3;
  options.finger_bases_mm = {{-depth_mm, base_mm}, {-depth_mm, -base_mm}};
  options.height_px = 640;
  const GridFigureLayout lay(layout_summary, options);
  const double step = r.info.step_mm;

  write_figure_files(dir, "prob", options.width_px, options.height_px, [&](cairo_t* cr) {
    for (int p = 0; p < static_cast<int>(lay.panels().size()); ++p) {
      const ControllerProbability* c = nullptr;
      for (const auto& cp : r.controllers) {
        if (cp.name == lay.panels()[p]) c = &cp;
      }
      const double cx = lay.panel_left(p) + 0.5 * lay.panel_width();
      cairo_set_source_rgb(cr, 0, 0, 0);
      figure_font(cr, 17, true);
      text_at(cr, cx, 26,
              c->name + ": E[area] " + format_number("%.0f", c->expected_area_mm2) + " mm\u00b2",
              0.5);
      figure_font(cr, 12.5, false);
      text_at(cr, cx, 45,
              "95 % " + format_number("%.0f", c->area_ci_mm2.lo) + "\u2013" +
                  format_number("%.0f", c->area_ci_mm2.hi) + " mm\u00b2 over " +
                  std::to_string(r.repeats) + " repeats",
              0.5);
      const double cell_px = step * lay.mm_to_page();
      for (const CellProbability& cell : c->cells) {
        const auto tl = lay.to_page(p, (cell.ix + 0.5) * step, (cell.iy + 0.5) * step);
        const auto br = lay.to_page(p, (cell.ix - 0.5) * step, (cell.iy - 0.5) * step);
        const Rgb col = shade(cell.p);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        cairo_rectangle(cr, tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
        cairo_set_line_width(cr, 0.5);
        cairo_rectangle(cr, tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
        cairo_stroke(cr);
        if (cell_px >= 22 && cell.p > 0) {
          cairo_set_source_rgb(cr, 0, 0, 0);
          figure_font(cr, std::min(11.0, cell_px * 0.36), false);
          const auto mid = lay.cell_center(p, cell.ix, cell.iy);
          text_at(cr, mid[0], mid[1] + 4, format_number("%.1f", cell.p), 0.5);
        }
        if (cell.ix == 0 && cell.iy == 0) {
          cairo_set_source_rgb(cr, kNominalColour.r, kNominalColour.g, kNominalColour.b);
          cairo_set_line_width(cr, 2.0);
          cairo_rectangle(cr, tl[0] + 1, tl[1] + 1, br[0] - tl[0] - 2, br[1] - tl[1] - 2);
          cairo_stroke(cr);
        }
      }
      if (p == 0) {
        cairo_set_source_rgb(cr, kFingerBaseColour.r, kFingerBaseColour.g, kFingerBaseColour.b);
        for (const auto& f : options.finger_bases_mm) {
          const auto at = lay.to_page(p, f[0], f[1]);
          cairo_arc(cr, at[0], at[1], 4.0, 0, 6.2832);
          cairo_fill(cr);
        }
      }
    }
    // colour bar
    const double x0 = 60, y0 = options.height_px - 40, w = 240, h = 14;
    for (int i = 0; i < 100; ++i) {
      const Rgb col = shade(i / 99.0);
      cairo_set_source_rgb(cr, col.r, col.g, col.b);
      cairo_rectangle(cr, x0 + w * i / 100.0, y0, w / 100.0 + 0.5, h);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, x0, y0, w, h);
    cairo_stroke(cr);
    figure_font(cr, 12, false);
    text_at(cr, x0, y0 + h + 14, "p = 0", 0.5);
    text_at(cr, x0 + w, y0 + h + 14, "1", 0.5);
    text_at(cr, x0 + w + 20, y0 + 11,
            "success probability per cell (robot below the page; +x up, +y left; offsets of " +
                format_number("%.1f", step) + " mm cells)",
            0.0);
  });
}

}  // namespace rg
