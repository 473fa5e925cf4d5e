#include "vision/simulated_detector.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace rg {

namespace {

struct Extent {
  PixelBox box{1 << 30, 1 << 30, -1, -1};
  int pixels = 0;
};

// each labelled object's box around its visible pixels, in id order
std::map<int, Extent> visible_extents(const RgbdFrame& frame,
                                      const std::map<int, std::string>& labels) {
  std::map<int, Extent> seen;
  for (int v = 0; v < frame.intrinsics.height; ++v) {
    for (int u = 0; u < frame.intrinsics.width; ++u) {
      const int id = frame.object[frame.index(u, v)];
      if (!labels.count(id)) continue;
      Extent& e = seen[id];
      e.box.u0 = std::min(e.box.u0, u);
      e.box.v0 = std::min(e.box.v0, v);
      e.box.u1 = std::max(e.box.u1, u);
      e.box.v1 = std::max(e.box.v1, v);
      ++e.pixels;
    }
  }
  return seen;
}

PixelBox clamp_box(PixelBox b, int w, int h) {
  b.u0 = std::clamp(b.u0, 0, w - 1);
  b.u1 = std::clamp(b.u1, 0, w - 1);
  b.v0 = std::clamp(b.v0, 0, h - 1);
  b.v1 = std::clamp(b.v1, 0, h - 1);
  return b;
}

}  // namespace

SimulatedDetector::SimulatedDetector(std::map<int, std::string> labels, const DetectorNoise& noise)
    : labels_(std::move(labels)), noise_(noise), rng_(noise.seed) {
  if (!(noise.miss_rate >= 0 && noise.miss_rate <= 1)) {
    throw ConfigError("detector miss rate must be in [0, 1]");
  }
}

void SimulatedDetector::detect(const RgbdFrame& frame, std::vector<Detection>& out) {
  out.clear();
  add_true_detections(frame, out);
  if (noise_.false_positives > 0 && !labels_.empty()) add_false_positives(frame, out);
}

void SimulatedDetector::add_true_detections(const RgbdFrame& frame, std::vector<Detection>& out) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 1.0);
  auto jittered = [&](int x) {
    return x + static_cast<int>(std::lround(noise_.box_jitter_px * jitter(rng_)));
  };
  // std::map iterates in id order: the random draws do not depend on pixel order
  for (const auto& [id, e] : visible_extents(frame, labels_)) {
    if (e.pixels < noise_.min_pixels) continue;
    if (unit(rng_) < noise_.miss_rate) continue;
    Detection d;
    d.label = labels_.at(id);
    d.truth_body = id;
    d.score = std::min(1.0, 0.5 + 0.5 * e.pixels / 4000.0);
    d.box = e.box;
    if (noise_.box_jitter_px > 0) {
      d.box = {jittered(e.box.u0), jittered(e.box.v0), jittered(e.box.u1), jittered(e.box.v1)};
    }
    d.box = clamp_box(d.box, w, h);
    if (!d.box.empty()) out.push_back(d);
  }
}

void SimulatedDetector::add_false_positives(const RgbdFrame& frame, std::vector<Detection>& out) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::poisson_distribution<int> count(noise_.false_positives);
  std::vector<std::string> classes;
  for (const auto& [id, label] : labels_) {
    if (std::find(classes.begin(), classes.end(), label) == classes.end()) {
      classes.push_back(label);
    }
  }
  std::sort(classes.begin(), classes.end());
  const int n = count(rng_);
  for (int i = 0; i < n; ++i) {
    // a box of a plausible object size anywhere in the image
    const int bw = 30 + static_cast<int>(unit(rng_) * 60);
    const int bh = 30 + static_cast<int>(unit(rng_) * 80);
    const int u0 = static_cast<int>(unit(rng_) * (w - bw));
    const int v0 = static_cast<int>(unit(rng_) * (h - bh));
    Detection d;
    d.label = classes[static_cast<std::size_t>(unit(rng_) * classes.size()) % classes.size()];
    d.box = clamp_box({u0, v0, u0 + bw - 1, v0 + bh - 1}, w, h);
    d.score = 0.3 + 0.4 * unit(rng_);
    out.push_back(d);
  }
}

}  // namespace rg
