#pragma once
// A strip chart under the video: the seven ToF readings of the last few seconds against the
// field threshold, and the controller's phase as a coloured band, so a viewer sees why a grasp
// triggered (which rays dropped below the threshold just before the phase changed). Drawn with
// Cairo into an RGB image that SceneRenderer::draw_pixels puts into the frame.

#include <array>
#include <deque>
#include <string>
#include <vector>

#include "core/sensor_frame.h"

namespace rg {

class StripChart {
 public:
  // `window`: seconds shown; readings are clipped to [0, max_range]; `threshold` is drawn dashed.
  StripChart(int width, int height, double window, double max_range, double threshold);

  // One sample per frame; a time before the last one (a restarted trial) clears the history.
  void add(double time, const std::array<double, kNumProximity>& tof, const std::string& phase);
  // Draws the chart; the image is 3 * width * height bytes, rows bottom-up (OpenGL order).
  const std::vector<unsigned char>& draw();

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Sample {
    double time;
    std::array<double, kNumProximity> tof;
    std::string phase;
  };
  int width_, height_;
  double window_, max_range_, threshold_;
  std::deque<Sample> samples_;
  std::vector<unsigned char> argb_, rgb_;
};

}  // namespace rg
