#include "experiment/figure_file.h"

#include <cairo-svg.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace rg {
namespace {

void check(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(what + ": " + cairo_status_to_string(status));
  }
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": rename from " + tmp + " failed: " + ec.message());
}

}  // namespace

void write_figure_files(const std::string& dir, const std::string& stem, int width_px,
                        int height_px, const std::function<void(cairo_t*)>& draw) {
  const std::filesystem::path out(dir);
  std::filesystem::create_directories(out);
  const std::string png = (out / (stem + ".png")).string();
  const std::string svg = (out / (stem + ".svg")).string();
  {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw(cr);
    const cairo_status_t drawn = cairo_status(cr);
    cairo_destroy(cr);
    const cairo_status_t written = drawn == CAIRO_STATUS_SUCCESS
                                       ? cairo_surface_write_to_png(surface, (png + ".tmp").c_str())
                                       : drawn;
    cairo_surface_destroy(surface);
    check(written, png + ".tmp");
    rename_into_place(png + ".tmp", png);
  }
  {
    cairo_surface_t* surface =
        cairo_svg_surface_create((svg + ".tmp").c_str(), width_px, height_px);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    draw(cr);
    const cairo_status_t drawn = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t written = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    check(drawn != CAIRO_STATUS_SUCCESS ? drawn : written, svg + ".tmp");
    // Cairo numbers its surfaces with a process-wide counter: a fixed id keeps the bytes fixed
    std::string text;
    {
      std::ifstream in(svg + ".tmp", std::ios::binary);
      std::ostringstream buffer;
      buffer << in.rdbuf();
      text =
          std::regex_replace(buffer.str(), std::regex("id=\"surface[0-9]+\""), "id=\"surface1\"");
    }
    {
      std::ofstream out_file(svg + ".tmp", std::ios::binary | std::ios::trunc);
      out_file << text;
      if (!out_file) throw std::runtime_error(svg + ".tmp: cannot write");
    }
    rename_into_place(svg + ".tmp", svg);
  }
}

}  // namespace rg
