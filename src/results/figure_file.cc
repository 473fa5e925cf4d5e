#include "results/figure_file.h"

#include <cairo-svg.h>

#include <filesystem>
#include <regex>
#include <stdexcept>

#include "core/atomic_file.h"

namespace rg {
namespace {

void check(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(what + ": " + cairo_status_to_string(status));
  }
}

// Cairo writes its files through this: the bytes stay in memory until the atomic write
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void draw_on_white(cairo_surface_t* surface, const std::function<void(cairo_t*)>& draw,
                   const std::string& path) {
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw(cr);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  check(drawn, path);
}

std::string png_bytes(int width_px, int height_px, const std::function<void(cairo_t*)>& draw,
                      const std::string& path) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
  std::string bytes;
  try {
    draw_on_white(surface, draw, path);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  const cairo_status_t written = cairo_surface_write_to_png_stream(surface, append_bytes, &bytes);
  cairo_surface_destroy(surface);
  check(written, path);
  return bytes;
}

std::string svg_bytes(int width_px, int height_px, const std::function<void(cairo_t*)>& draw,
                      const std::string& path) {
  std::string bytes;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(append_bytes, &bytes, width_px, height_px);
  try {
    draw_on_white(surface, draw, path);
  } catch (...) {
    cairo_surface_destroy(surface);
    throw;
  }
  cairo_surface_finish(surface);
  const cairo_status_t written = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check(written, path);
  // Cairo numbers its surfaces with a process-wide counter: a fixed id keeps the bytes fixed
  return std::regex_replace(bytes, std::regex("id=\"surface[0-9]+\""), "id=\"surface1\"");
}

}  // namespace

void write_figure_files(const std::string& dir, const std::string& stem, int width_px,
                        int height_px, const std::function<void(cairo_t*)>& draw) {
  const std::filesystem::path out(dir);
  std::filesystem::create_directories(out);
  const std::string png = (out / (stem + ".png")).string();
  const std::string svg = (out / (stem + ".svg")).string();
  write_file_atomically(png, png_bytes(width_px, height_px, draw, png));
  write_file_atomically(svg, svg_bytes(width_px, height_px, draw, svg));
}

}  // namespace rg
