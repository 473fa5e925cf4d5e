#pragma once
// Text on the study figures (grid, line and probability figures): one font and one way to place
// a string, so every figure reads alike.

#include <cairo.h>

#include <string>

namespace rg {

// The figures' sans-serif face at `size` [px], bold or regular.
void figure_font(cairo_t* cr, double size, bool bold);

// The advance width of `s` [px] in the current font.
double text_width(cairo_t* cr, const std::string& s);

// Draws `s` with its baseline at y; `align` 0 puts its left end at x, 0.5 its centre, 1 its right.
void text_at(cairo_t* cr, double x, double y, const std::string& s, double align);

// `v` through one printf conversion (`format` such as "%.1f"), for labels.
std::string format_number(const char* format, double v);

}  // namespace rg
