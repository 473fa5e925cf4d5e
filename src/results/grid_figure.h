#pragma once
// The grid study's figure, drawn like the paper's Fig. 6: one panel per controller, left to right
// baseline, partial, full. Each panel is the table plane seen from above with the robot below
// the page, as in the paper: world +x (forward, the approach direction) points up the page and
// world +y points to the left. Cells are object offsets from the nominal grasp location [mm].
//
// A panel's success cells are coloured by the first controller (left to right) that also
// succeeds there: the baseline set light grey, the partial set's extra cells light blue, the
// full set's extra cells green. Failures are white; the nominal location is dark grey (only an
// outline when that controller failed there); the finger bases are red dots on the left-most
// panel. Written as DIR/grid.png and DIR/grid.svg.

#include <array>
#include <string>
#include <vector>

#include "control/controller_table.h"
#include "results/study_summary.h"

namespace rg {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;  // [0, 1]
};

constexpr Rgb rgb_of(const std::array<double, 3>& c) { return {c[0], c[1], c[2]}; }

// the controllers' colours are their rows' (control/controller_table.h)
inline constexpr Rgb kBaselineSetColour = rgb_of(kPaperControllers[0].set_colour);
inline constexpr Rgb kPartialExtraColour = rgb_of(kPaperControllers[1].set_colour);
inline constexpr Rgb kFullExtraColour = rgb_of(kPaperControllers[2].set_colour);
inline constexpr Rgb kNominalColour{0.30, 0.30, 0.30};
inline constexpr Rgb kFailureColour{1.0, 1.0, 1.0};
inline constexpr Rgb kFingerBaseColour{0.85, 0.10, 0.10};

// The colour a controller's own success cells have (its "extra" colour).
Rgb controller_colour(const std::string& controller);

struct GridFigureOptions {
  // finger base positions relative to the nominal grasp location, world (x, y) [mm]; the palm
  // sits grasp_depth behind the nominal location and the bases at +-56.5 mm beside it, e.g.
  // {{-grasp_depth, 56.5}, {-grasp_depth, -56.5}}
  std::vector<std::array<double, 2>> finger_bases_mm;
  // after the grid size and the scenario under the legend, e.g. the approach the study ran
  std::string caption;
  // a second row of panels below (height_px more): the successes that were also set down
  bool set_down_row = false;
  std::string title_prefix;  // before each panel's title
  int width_px = 1500;
  int height_px = 600;
};

// Where things land on the page (pixels of the PNG, points of the SVG; origin top-left). Shared by
// the drawing and the tests.
class GridFigureLayout {
 public:
  GridFigureLayout(const StudySummary& summary, const GridFigureOptions& options);

  // panel order: the summary's controllers, sorted baseline, partial, full, others
  const std::vector<std::string>& panels() const { return panels_; }
  // page position of a world offset (dx, dy) [mm] in a panel
  std::array<double, 2> to_page(int panel, double dx_mm, double dy_mm) const;
  std::array<double, 2> cell_center(int panel, int ix, int iy) const;
  double mm_to_page() const { return scale_; }
  double panel_left(int panel) const { return panel * panel_width_; }
  double panel_width() const { return panel_width_; }
  const std::string& title_prefix() const { return title_prefix_; }

 private:
  std::vector<std::string> panels_;
  std::string title_prefix_;
  double step_mm_ = 12.5;
  double panel_width_ = 0.0;
  double scale_ = 1.0;                      // page units per mm
  double u_min_ = 0.0;                      // view's smallest -dy [mm]
  double v_max_ = 0.0;                      // view's largest dx [mm]
  double origin_x_ = 0.0, origin_y_ = 0.0;  // page position of (u_min, v_max) in panel 0
};

// Writes DIR/grid.png and DIR/grid.svg, each through a temporary file and a rename. Throws
// std::runtime_error when Cairo fails.
void write_grid_figure(const StudySummary& summary, const GridFigureOptions& options,
                       const std::string& dir);

}  // namespace rg
