#include "render/strip_chart.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

namespace rg {
namespace {

constexpr const char* kRayNames[kNumProximity] = {"out_l", "fwd_l", "in_l", "palm",
                                                  "in_r",  "fwd_r", "out_r"};
// left rays blue-ish, the palm black, right rays red-ish: a side reads at a glance
constexpr double kRayColour[kNumProximity][3] = {
    {0.35, 0.55, 0.95}, {0.10, 0.30, 0.85}, {0.05, 0.65, 0.75}, {0.10, 0.10, 0.10},
    {0.90, 0.55, 0.10}, {0.85, 0.15, 0.15}, {0.75, 0.25, 0.65}};
constexpr double kPhaseColour[8][3] = {{0.80, 0.86, 0.95}, {0.98, 0.85, 0.55}, {0.70, 0.90, 0.70},
                                       {0.95, 0.70, 0.70}, {0.85, 0.75, 0.95}, {0.75, 0.92, 0.92},
                                       {0.92, 0.92, 0.70}, {0.85, 0.85, 0.85}};
constexpr double kBand = 18;   // [px] phase band height
constexpr double kMargin = 8;  // [px] left and right of the plot

// the phase without its trigger: one colour per phase, whatever triggered it
std::string phase_name(const std::string& phase) { return phase.substr(0, phase.find(" (")); }

const double* phase_colour(const std::string& phase) {
  return kPhaseColour[std::hash<std::string>{}(phase_name(phase)) % 8];
}

}  // namespace

StripChart::StripChart(int width, int height, double window, double max_range, double threshold)
    : width_(width),
      height_(height),
      window_(window),
      max_range_(max_range),
      threshold_(threshold),
      argb_(4 * static_cast<std::size_t>(width) * height),
      rgb_(3 * static_cast<std::size_t>(width) * height) {}

void StripChart::add(double time, const std::array<double, kNumProximity>& tof,
                     const std::string& phase) {
  if (!samples_.empty() && time < samples_.back().time) samples_.clear();
  samples_.push_back({time, tof, phase});
  while (samples_.size() > 2 && samples_[1].time < time - window_) samples_.pop_front();
}

const std::vector<unsigned char>& StripChart::draw() {
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, width_);
  argb_.resize(static_cast<std::size_t>(stride) * height_);
  cairo_surface_t* surface = cairo_image_surface_create_for_data(argb_.data(), CAIRO_FORMAT_RGB24,
                                                                 width_, height_, stride);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, std::clamp(height_ / 14.0, 9.0, 14.0));

  const double x0 = kMargin, x1 = width_ - kMargin, y_top = kBand + 6, y_bottom = height_ - 14.0;
  const double t_end = samples_.empty() ? window_ : std::max(samples_.back().time, window_);
  const double t_start = t_end - window_;
  auto x_of = [&](double t) { return x0 + (t - t_start) / window_ * (x1 - x0); };
  auto y_of = [&](double d) {
    return y_bottom - std::clamp(d, 0.0, max_range_) / max_range_ * (y_bottom - y_top);
  };

  // the phase band, each phase named where it starts
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const double a = std::max(x_of(samples_[i].time), x0);
    const double b = x_of(samples_[std::min(i + 1, samples_.size() - 1)].time);
    const double* c = phase_colour(samples_[i].phase);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_rectangle(cr, a, 2, std::max(b - a, 1.0), kBand);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    if (i > 0 && samples_[i].phase == samples_[i - 1].phase) continue;
    cairo_move_to(cr, std::max(x_of(samples_[i].time), x0) + 3, kBand - 3);
    cairo_show_text(cr, samples_[i].phase.c_str());
  }

  // axes: the range and the field threshold
  cairo_set_line_width(cr, 1);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_rectangle(cr, x0, y_top, x1 - x0, y_bottom - y_top);
  cairo_stroke(cr);
  const double dash[] = {4, 3};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_move_to(cr, x0, y_of(threshold_));
  cairo_line_to(cr, x1, y_of(threshold_));
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  char label[64];
  std::snprintf(label, sizeof(label), "field %.0f mm", threshold_ * 1e3);
  cairo_move_to(cr, x1 - 80, y_of(threshold_) - 3);
  cairo_show_text(cr, label);
  std::snprintf(label, sizeof(label), "ToF 0..%.0f mm, last %.0f s", max_range_ * 1e3, window_);
  cairo_move_to(cr, x0, height_ - 2.0);
  cairo_show_text(cr, label);
  // the ray names in their colours along the bottom line: legible at any chart height
  cairo_text_extents_t ext;
  cairo_text_extents(cr, label, &ext);
  double lx = x0 + ext.x_advance + 12;
  for (int r = 0; r < kNumProximity; ++r) {
    cairo_set_source_rgb(cr, kRayColour[r][0], kRayColour[r][1], kRayColour[r][2]);
    cairo_move_to(cr, lx, height_ - 2.0);
    cairo_show_text(cr, kRayNames[r]);
    cairo_text_extents(cr, kRayNames[r], &ext);
    lx += ext.x_advance + 8;
  }

  // the readings
  cairo_set_line_width(cr, 1.5);
  for (int r = 0; r < kNumProximity; ++r) {
    const double* c = kRayColour[r];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const double x = std::max(x_of(samples_[i].time), x0), y = y_of(samples_[i].tof[r]);
      if (i == 0) {
        cairo_move_to(cr, x, y);
      } else {
        cairo_line_to(cr, x, y);
      }
    }
    cairo_stroke(cr);
  }
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);

  // Cairo's 0x00RRGGBB words, top row first -> RGB bytes, bottom row first
  for (int v = 0; v < height_; ++v) {
    const auto* src =
        reinterpret_cast<const std::uint32_t*>(argb_.data() + static_cast<std::size_t>(v) * stride);
    unsigned char* dst = rgb_.data() + 3 * static_cast<std::size_t>(height_ - 1 - v) * width_;
    for (int u = 0; u < width_; ++u) {
      dst[3 * u] = static_cast<unsigned char>(src[u] >> 16);
      dst[3 * u + 1] = static_cast<unsigned char>(src[u] >> 8);
      dst[3 * u + 2] = static_cast<unsigned char>(src[u]);
    }
  }
  return rgb_;
}

}  // namespace rg
