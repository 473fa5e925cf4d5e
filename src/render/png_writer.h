#pragma once
// PNG files for single frames (libpng): 8-bit RGB colour and 16-bit grey (depth in millimetres,
// labels). Rows top-down. Written atomically (core/atomic_file.h), so a reader never sees half a
// file. Throws std::runtime_error when the file cannot be written.

#include <cstdint>
#include <string>

namespace rg {

void write_png_rgb8(const std::string& path, int width, int height, const std::uint8_t* rgb);
void write_png_gray16(const std::string& path, int width, int height, const std::uint16_t* gray);

}  // namespace rg
