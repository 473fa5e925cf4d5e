#include "render/png_writer.h"

#include <png.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"

namespace rg {
namespace {

void write_png(const std::string& path, int width, int height, int bit_depth, int color_type,
               const std::uint8_t* data, int row_bytes) {
  AtomicFile file(path);
  std::FILE* f = file.open();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": libpng failed to write the image");
  }
  png_init_io(png, f);
  // frames are written often: fast compression matters more than size
  png_set_compression_level(png, 1);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // PNG is big-endian; our samples are host order
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(data + static_cast<std::size_t>(y) * row_bytes));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  file.commit();
}

}  // namespace

void write_png_rgb8(const std::string& path, int width, int height, const std::uint8_t* rgb) {
  write_png(path, width, height, 8, PNG_COLOR_TYPE_RGB, rgb, 3 * width);
}

void write_png_gray16(const std::string& path, int width, int height, const std::uint16_t* gray) {
  write_png(path, width, height, 16, PNG_COLOR_TYPE_GRAY,
            reinterpret_cast<const std::uint8_t*>(gray), 2 * width);
}

}  // namespace rg
