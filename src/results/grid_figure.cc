#include "results/grid_figure.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "control/controller_table.h"
#include "results/figure_file.h"
#include "results/figure_text.h"

namespace rg {

namespace {

// page margins of one panel: title above, tick labels left and below, the legend at the bottom.
constexpr double kPanelTop = 62.0, kPanelBottom = 92.0, kPanelLeft = 62.0, kPanelRight = 18.0;
constexpr double kViewMarginMm = 8.0;  // room around finger bases outside the grid
void set_colour(cairo_t* cr, const Rgb& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

const AreaIncrease* find_increase(const StudySummary& s, const std::string& num,
                                  const std::string& den) {
  for (const AreaIncrease& a : s.increases) {
    if (a.num == num && a.den == den && a.valid) return &a;
  }
  return nullptr;
}

struct PanelSets {
  std::set<GridCell> success, tried, inside;
};

// a cell that is not a trial (the object started inside the hand): pale, cross-hatched
void hatch_inside(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_set_source_rgb(cr, 0.95, 0.95, 0.95);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  cairo_set_line_width(cr, 0.7);
  for (const double f : {0.0, 0.5}) {
    cairo_move_to(cr, x0 + f * (x1 - x0), y1);
    cairo_line_to(cr, x1, y0 + f * (y1 - y0));
    cairo_move_to(cr, x0, y1 - f * (y1 - y0));
    cairo_line_to(cr, x1 - f * (x1 - x0), y0);
  }
  cairo_stroke(cr);
}

// the area and its increase over the baseline, as in the paper's caption, and the counts under it
void draw_panel_title(cairo_t* cr, const StudySummary& s, const GridFigureLayout& lay, int p) {
  const std::string& name = lay.panels()[p];
  const ControllerSummary* c = s.find(name);
  const double cx = lay.panel_left(p) + 0.5 * lay.panel_width();
  std::string title =
      lay.title_prefix() + name + ": " + format_number("%.0f", c->area_mm2) + " mm\u00b2";
  if (const AreaIncrease* a = find_increase(s, name, "baseline")) {
    title += " (" + format_number("%+.1f%%", a->pct) + ")";
  }
  set_colour(cr, {0, 0, 0});
  figure_font(cr, 18, true);
  text_at(cr, cx, 26, title, 0.5);
  const int inside = static_cast<int>(c->inside_hand_cells.size());
  std::string sub =
      std::to_string(c->successes) + " of " + std::to_string(c->trials - inside) + " trials";
  for (const AreaIncrease& a : s.increases) {
    if (a.valid && a.num == name && a.den != "baseline") {
      sub += ", " + format_number("%+.1f%%", a.pct) + " vs " + a.den;
    }
  }
  if (!c->bounded) sub += " \u2014 successes on the border: widen the grid";
  figure_font(cr, 12.5, false);
  if (!c->bounded) set_colour(cr, kFingerBaseColour);
  text_at(cr, cx, 45, sub, 0.5);
}

// a cell's colour: that of the first panel (left to right) that also succeeds there
Rgb cell_colour(const GridFigureLayout& lay, int p, const std::vector<PanelSets>& sets,
                const GridCell& cell) {
  if (sets[p].success.count(cell) == 0) return kFailureColour;
  if (cell == GridCell{0, 0}) return kNominalColour;
  for (int j = 0; j < p; ++j) {
    if (sets[j].success.count(cell) > 0) return controller_colour(lay.panels()[j]);
  }
  return controller_colour(lay.panels()[p]);
}

void draw_cells(cairo_t* cr, const StudyInfo& info, const GridFigureLayout& lay, int p,
                const std::vector<PanelSets>& sets) {
  const double step = info.step_mm;
  for (int ix = info.ix_min; ix <= info.ix_max; ++ix) {
    for (int iy = info.iy_min; iy <= info.iy_max; ++iy) {
      const auto tl = lay.to_page(p, (ix + 0.5) * step, (iy + 0.5) * step);
      const auto br = lay.to_page(p, (ix - 0.5) * step, (iy - 0.5) * step);
      const GridCell cell{ix, iy};
      set_colour(cr, cell_colour(lay, p, sets, cell));
      cairo_rectangle(cr, tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]);
      cairo_fill(cr);
      if (sets[p].inside.count(cell) > 0) {
        hatch_inside(cr, tl[0], tl[1], br[0], br[1]);
      } else if (sets[p].tried.count(cell) == 0) {
        // not run (an interrupted study): a diagonal hatch, so it is not read as a failure.
        cairo_set_source_rgb(cr, 0.65, 0.65, 0.65);
        cairo_set_line_width(cr, 0.8);
        cairo_move_to(cr, tl[0], br[1]);
        cairo_line_to(cr, br[0], tl[1]);
        cairo_stroke(cr);
      } else if (ix == 0 && iy == 0 && sets[p].success.count(cell) == 0) {
        set_colour(cr, kNominalColour);
        cairo_set_line_width(cr, 2.0);
        cairo_rectangle(cr, tl[0] + 1, tl[1] + 1, br[0] - tl[0] - 2, br[1] - tl[1] - 2);
        cairo_stroke(cr);
      }
    }
  }
}

// the grid's corners on the page: top left, bottom right
std::array<std::array<double, 2>, 2> grid_corners(const StudyInfo& info,
                                                  const GridFigureLayout& lay, int p) {
  const double step = info.step_mm;
  return {lay.to_page(p, (info.ix_max + 0.5) * step, (info.iy_max + 0.5) * step),
          lay.to_page(p, (info.ix_min - 0.5) * step, (info.iy_min - 0.5) * step)};
}

// thin lines between the cells, then the grid's outline
void draw_grid_lines(cairo_t* cr, const StudyInfo& info, const GridFigureLayout& lay, int p) {
  const auto [g_tl, g_br] = grid_corners(info, lay, p);
  const int nx = info.ix_max - info.ix_min + 1, ny = info.iy_max - info.iy_min + 1;
  const double cell_px = info.step_mm * lay.mm_to_page();
  cairo_set_source_rgb(cr, 0.72, 0.72, 0.72);
  cairo_set_line_width(cr, 0.5);
  for (int i = 1; i < nx; ++i) {
    cairo_move_to(cr, g_tl[0], g_tl[1] + i * cell_px);
    cairo_line_to(cr, g_br[0], g_tl[1] + i * cell_px);
  }
  for (int i = 1; i < ny; ++i) {
    cairo_move_to(cr, g_tl[0] + i * cell_px, g_tl[1]);
    cairo_line_to(cr, g_tl[0] + i * cell_px, g_br[1]);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, g_tl[0], g_tl[1], g_br[0] - g_tl[0], g_br[1] - g_tl[1]);
  cairo_stroke(cr);
}

// ticks every 50 mm (25 mm on a small grid) on the left (x) and below (y), with the axis names;
// drawn with the outline's 1 px line
void draw_axes(cairo_t* cr, const StudyInfo& info, const GridFigureLayout& lay, int p) {
  const double step = info.step_mm;
  const auto [g_tl, g_br] = grid_corners(info, lay, p);
  const int nx = info.ix_max - info.ix_min + 1, ny = info.iy_max - info.iy_min + 1;
  const double span = std::max(nx, ny) * step;
  const double tick = span > 200.0 ? 50.0 : 25.0;
  figure_font(cr, 11, false);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  for (double v = std::ceil((info.ix_min - 0.5) * step / tick) * tick;
       v <= (info.ix_max + 0.5) * step; v += tick) {
    const auto q = lay.to_page(p, v, (info.iy_max + 0.5) * step);
    cairo_move_to(cr, q[0] - 4, q[1]);
    cairo_line_to(cr, q[0], q[1]);
    cairo_stroke(cr);
    text_at(cr, q[0] - 6, q[1] + 4, format_number("%.0f", v), 1.0);
  }
  for (double v = std::ceil((info.iy_min - 0.5) * step / tick) * tick;
       v <= (info.iy_max + 0.5) * step; v += tick) {
    const auto q = lay.to_page(p, (info.ix_min - 0.5) * step, v);
    cairo_move_to(cr, q[0], q[1]);
    cairo_line_to(cr, q[0], q[1] + 4);
    cairo_stroke(cr);
    text_at(cr, q[0], q[1] + 16, format_number("%.0f", v), 0.5);
  }
  text_at(cr, 0.5 * (g_tl[0] + g_br[0]), g_br[1] + 32, "y [mm] (+y to the left)", 0.5);
  cairo_save(cr);
  cairo_move_to(cr, lay.panel_left(p) + 16, 0.5 * (g_tl[1] + g_br[1]));
  cairo_rotate(cr, -std::numbers::pi / 2);
  cairo_rel_move_to(cr, -0.5 * text_width(cr, "x [mm] (forward)"), 0);
  cairo_show_text(cr, "x [mm] (forward)");
  cairo_restore(cr);
}

void draw_finger_bases(cairo_t* cr, const StudyInfo& info, const GridFigureLayout& lay, int p,
                       const GridFigureOptions& options) {
  const double cell_px = info.step_mm * lay.mm_to_page();
  set_colour(cr, kFingerBaseColour);
  for (const auto& f : options.finger_bases_mm) {
    const auto q = lay.to_page(p, f[0], f[1]);
    cairo_arc(cr, q[0], q[1], std::max(4.0, 0.3 * cell_px), 0, 2 * std::numbers::pi);
    cairo_fill(cr);
  }
}

void draw_panel(cairo_t* cr, const StudySummary& s, const GridFigureLayout& lay, int p,
                const std::vector<PanelSets>& sets, const GridFigureOptions& options) {
  draw_panel_title(cr, s, lay, p);
  draw_cells(cr, s.info, lay, p, sets);
  draw_grid_lines(cr, s.info, lay, p);
  draw_axes(cr, s.info, lay, p);
  // only on the left-most panel, as in the paper
  if (p == 0) draw_finger_bases(cr, s.info, lay, p, options);
}

void draw_legend(cairo_t* cr, const StudySummary& s, const GridFigureLayout& lay,
                 const GridFigureOptions& options, bool any_not_run, bool any_inside) {
  struct Item {
    Rgb colour;
    std::string label;
    int kind;  // 0 swatch, 1 dot, 2 hatched, 3 cross-hatched
  };
  std::vector<Item> items;
  for (std::size_t j = 0; j < lay.panels().size(); ++j) {
    const std::string& n = lay.panels()[j];
    items.push_back({controller_colour(n), j == 0 ? n + " set" : "added by " + n, 0});
  }
  items.push_back({kNominalColour, "nominal location", 0});
  items.push_back({kFailureColour, "failure", 0});
  if (any_not_run) items.push_back({kFailureColour, "not run", 2});
  if (any_inside) items.push_back({{0.95, 0.95, 0.95}, "inside the hand at the start", 3});
  if (!options.finger_bases_mm.empty()) items.push_back({kFingerBaseColour, "finger base", 1});
  const std::string note = format_number("%.1f mm grid", s.info.step_mm) + " \u00b7 " +
                           s.info.scenario +
                           (options.caption.empty() ? "" : " \u00b7 " + options.caption);

  figure_font(cr, 13, false);
  constexpr double kBox = 14.0, kGap = 8.0, kSpace = 26.0;
  double total = text_width(cr, note);
  for (const Item& it : items) total += kBox + kGap + text_width(cr, it.label) + kSpace;
  const double page_w = lay.panel_width() * static_cast<double>(lay.panels().size());
  double x = std::max(10.0, 0.5 * (page_w - total));
  const double y = options.height_px - 22.0;
  for (const Item& it : items) {
    if (it.kind == 1) {
      set_colour(cr, it.colour);
      cairo_arc(cr, x + 0.5 * kBox, y - 0.5 * kBox + 4, 5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    } else {
      set_colour(cr, it.colour);
      cairo_rectangle(cr, x, y - kBox + 4, kBox, kBox);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
      cairo_set_line_width(cr, 0.8);
      cairo_stroke(cr);
      if (it.kind == 3) {
        hatch_inside(cr, x, y - kBox + 4, x + kBox, y + 4);
      } else if (it.kind == 2) {
        cairo_move_to(cr, x, y + 4);
        cairo_line_to(cr, x + kBox, y - kBox + 4);
        cairo_stroke(cr);
      }
    }
    set_colour(cr, {0, 0, 0});
    text_at(cr, x + kBox + kGap, y + 2, it.label, 0.0);
    x += kBox + kGap + text_width(cr, it.label) + kSpace;
  }
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  text_at(cr, x, y + 2, note, 0.0);
}

// one row of panels, a controller each (GridFigureOptions::title_prefix before each title)
void draw_row(cairo_t* cr, const StudySummary& s, const GridFigureOptions& options, bool legend) {
  const GridFigureLayout lay(s, options);
  std::vector<PanelSets> sets;
  bool any_not_run = false, any_inside = false;
  for (const std::string& n : lay.panels()) {
    const ControllerSummary* c = s.find(n);
    PanelSets ps;
    ps.success.insert(c->success_cells.begin(), c->success_cells.end());
    ps.tried.insert(c->tried_cells.begin(), c->tried_cells.end());
    ps.inside.insert(c->inside_hand_cells.begin(), c->inside_hand_cells.end());
    any_inside = any_inside || !c->inside_hand_cells.empty();
    any_not_run = any_not_run || !c->complete;
    sets.push_back(std::move(ps));
  }
  for (int p = 0; p < static_cast<int>(lay.panels().size()); ++p) {
    draw_panel(cr, s, lay, p, sets, options);
  }
  if (legend) draw_legend(cr, s, lay, options, any_not_run, any_inside);
}

// on the white page of write_figure_files: the paper's success (grasped and carried to the place)
// above, the same trials judged by their set-down below (GridFigureOptions::set_down_row)
void draw_figure(cairo_t* cr, const StudySummary& s, const GridFigureOptions& options) {
  if (!options.set_down_row) {
    draw_row(cr, s, options, true);
    return;
  }
  draw_row(cr, s, options, false);
  cairo_save(cr);
  cairo_translate(cr, 0, options.height_px);
  GridFigureOptions below = options;
  below.title_prefix = "set down, ";
  draw_row(cr, set_down_view(s), below, true);
  cairo_restore(cr);
}

}  // namespace

Rgb controller_colour(const std::string& controller) {
  if (const ControllerSpec* c = find_controller(controller)) return rgb_of(c->set_colour);
  return {0.99, 0.70, 0.38};  // a controller the table does not have
}

GridFigureLayout::GridFigureLayout(const StudySummary& s, const GridFigureOptions& options)
    : title_prefix_(options.title_prefix), step_mm_(s.info.step_mm) {
  for (const ControllerSummary& c : s.controllers) panels_.push_back(c.name);
  std::stable_sort(panels_.begin(), panels_.end(), controller_order_less);
  const StudyInfo& info = s.info;
  // view in (u, v) = (-dy, dx) [mm]: the grid, widened to show the finger bases.
  double u_min = -(info.iy_max + 0.5) * step_mm_, u_max = -(info.iy_min - 0.5) * step_mm_;
  double v_min = (info.ix_min - 0.5) * step_mm_, v_max = (info.ix_max + 0.5) * step_mm_;
  for (const auto& f : options.finger_bases_mm) {
    u_min = std::min(u_min, -f[1] - kViewMarginMm);
    u_max = std::max(u_max, -f[1] + kViewMarginMm);
    v_min = std::min(v_min, f[0] - kViewMarginMm);
    v_max = std::max(v_max, f[0] + kViewMarginMm);
  }
  const int n = std::max<int>(1, static_cast<int>(panels_.size()));
  panel_width_ = static_cast<double>(options.width_px) / n;
  const double inner_w = panel_width_ - kPanelLeft - kPanelRight;
  const double inner_h = options.height_px - kPanelTop - kPanelBottom;
  scale_ = std::min(inner_w / (u_max - u_min), inner_h / (v_max - v_min));
  u_min_ = u_min;
  v_max_ = v_max;
  origin_x_ = kPanelLeft + 0.5 * (inner_w - (u_max - u_min) * scale_);
  origin_y_ = kPanelTop + 0.5 * (inner_h - (v_max - v_min) * scale_);
}

std::array<double, 2> GridFigureLayout::to_page(int panel, double dx_mm, double dy_mm) const {
  return {panel * panel_width_ + origin_x_ + (-dy_mm - u_min_) * scale_,
          origin_y_ + (v_max_ - dx_mm) * scale_};
}

std::array<double, 2> GridFigureLayout::cell_center(int panel, int ix, int iy) const {
  return to_page(panel, ix * step_mm_, iy * step_mm_);
}

void write_grid_figure(const StudySummary& summary, const GridFigureOptions& options,
                       const std::string& dir) {
  write_figure_files(dir, "grid", options.width_px,
                     options.height_px * (options.set_down_row ? 2 : 1),
                     [&](cairo_t* cr) { draw_figure(cr, summary, options); });
}

}  // namespace rg
