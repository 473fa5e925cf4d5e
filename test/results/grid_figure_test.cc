#include "results/grid_figure.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "support/file_text.h"

namespace rg {
namespace {

namespace fs = std::filesystem;

constexpr int kHalf = 8;  // a 17 x 17 grid

// baseline succeeds on the 3 x 3 block around the nominal location, partial adds (0, +-2) and
// full adds (+3, 0); everything else fails.
StudySummary small_summary() {
  StudyInfo info;
  info.scenario = "test";
  info.ix_min = info.iy_min = -kHalf;
  info.ix_max = info.iy_max = kHalf;
  info.controllers = {"baseline", "partial", "full"};
  std::vector<TrialRecord> rows;
  int cell = 0;
  for (int ix = -kHalf; ix <= kHalf; ++ix) {
    for (int iy = -kHalf; iy <= kHalf; ++iy, ++cell) {
      const bool base = std::abs(ix) <= 1 && std::abs(iy) <= 1;
      const bool partial = base || (ix == 0 && std::abs(iy) == 2);
      const bool full = partial || (ix == 3 && iy == 0);
      for (const auto& [name, ok] :
           {std::pair{"baseline", base}, std::pair{"partial", partial}, std::pair{"full", full}}) {
        TrialRecord r;
        r.controller = name;
        r.cell = cell;
        r.ix = ix;
        r.iy = iy;
        r.success = ok;
        r.outcome = ok ? TrialOutcome::kSuccess : TrialOutcome::kMissed;
        rows.push_back(r);
      }
    }
  }
  return summarize_study(rows, info);
}

struct Png {
  cairo_surface_t* surface = nullptr;
  explicit Png(const fs::path& p) : surface(cairo_image_surface_create_from_png(p.c_str())) {}
  ~Png() { cairo_surface_destroy(surface); }
  // 0xRRGGBB at a page position (alpha is opaque: the figure paints a white background)
  std::uint32_t at(const std::array<double, 2>& q) const {
    cairo_surface_flush(surface);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(std::floor(q[1])) * stride);
    return row[static_cast<int>(std::floor(q[0]))] & 0xffffffu;
  }
};

std::uint32_t to_rgb(const Rgb& c) {
  const auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(v * 255.0)); };
  return byte(c.r) << 16 | byte(c.g) << 8 | byte(c.b);
}

// within 2 counts per channel (Cairo's rounding of doubles to 8 bits)
::testing::AssertionResult near_colour(std::uint32_t got, const Rgb& want) {
  const std::uint32_t w = to_rgb(want);
  for (int shift : {0, 8, 16}) {
    const int a = static_cast<int>(got >> shift & 0xff), b = static_cast<int>(w >> shift & 0xff);
    if (std::abs(a - b) > 2) {
      return ::testing::AssertionFailure() << std::hex << "got 0x" << got << ", want 0x" << w;
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(GridFigure, WritesPngAndSvgWithTheLegendColours) {
  const fs::path dir = fs::temp_directory_path() / ("rg_grid_figure_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const StudySummary s = small_summary();
  GridFigureOptions options;
  options.finger_bases_mm = {{-90.0, 56.5}, {-90.0, -56.5}};
  write_grid_figure(s, options, dir.string());

  ASSERT_TRUE(fs::exists(dir / "grid.png"));
  ASSERT_TRUE(fs::exists(dir / "grid.svg"));
  EXPECT_FALSE(rg::testing::temp_file_left(dir / "grid.png"));
  EXPECT_FALSE(rg::testing::temp_file_left(dir / "grid.svg"));
  std::ifstream svg(dir / "grid.svg");
  const std::string svg_text((std::istreambuf_iterator<char>(svg)),
                             std::istreambuf_iterator<char>());
  EXPECT_NE(svg_text.find("<svg"), std::string::npos);

  const Png png(dir / "grid.png");
  ASSERT_EQ(cairo_surface_status(png.surface), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(png.surface), 1500);
  EXPECT_EQ(cairo_image_surface_get_height(png.surface), 600);

  const GridFigureLayout lay(s, options);
  ASSERT_EQ(lay.panels(), (std::vector<std::string>{"baseline", "partial", "full"}));
  // every panel shows the baseline set in grey and the nominal location in dark grey
  for (int p = 0; p < 3; ++p) {
    EXPECT_TRUE(near_colour(png.at(lay.cell_center(p, 1, 1)), kBaselineSetColour)) << p;
    EXPECT_TRUE(near_colour(png.at(lay.cell_center(p, 0, 0)), kNominalColour)) << p;
    EXPECT_TRUE(near_colour(png.at(lay.cell_center(p, -5, 4)), kFailureColour)) << p;
  }
  EXPECT_TRUE(near_colour(png.at(lay.cell_center(0, 0, 2)), kFailureColour));
  EXPECT_TRUE(near_colour(png.at(lay.cell_center(1, 0, 2)), kPartialExtraColour));
  EXPECT_TRUE(near_colour(png.at(lay.cell_center(2, 0, -2)), kPartialExtraColour));
  EXPECT_TRUE(near_colour(png.at(lay.cell_center(1, 3, 0)), kFailureColour));
  EXPECT_TRUE(near_colour(png.at(lay.cell_center(2, 3, 0)), kFullExtraColour));
  // orientation: +x up the page, +y to the left
  EXPECT_LT(lay.cell_center(0, 3, 0)[1], lay.cell_center(0, 0, 0)[1]);
  EXPECT_LT(lay.cell_center(0, 0, 2)[0], lay.cell_center(0, 0, 0)[0]);
  // the finger bases are red on the left-most panel only
  EXPECT_TRUE(near_colour(png.at(lay.to_page(0, -90.0, 56.5)), kFingerBaseColour));
  EXPECT_FALSE(near_colour(png.at(lay.to_page(1, -90.0, 56.5)), kFingerBaseColour));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rg
