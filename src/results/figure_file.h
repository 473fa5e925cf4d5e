#pragma once
// Writes one Cairo drawing as DIR/<stem>.png and DIR/<stem>.svg, each through a temporary file
// and a rename (never a torn figure), with the SVG's surface id fixed so the same drawing always
// gives the same bytes. Throws std::runtime_error when Cairo fails.

#include <cairo.h>

#include <functional>
#include <string>

namespace rg {

void write_figure_files(const std::string& dir, const std::string& stem, int width_px,
                        int height_px, const std::function<void(cairo_t*)>& draw);

}  // namespace rg
