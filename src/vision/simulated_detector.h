#pragma once
// A detector built from the renderer's per-pixel object ids: each labelled object with enough
// visible pixels becomes a box around them, then the failure modes of a real detector are
// applied, seeded: misses, box jitter and false positives. It stands in for YOLOv7, which
// cannot be shipped here (Sec. V-B); the planner sees only labels and boxes.

#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "vision/detector.h"

namespace rg {

struct DetectorNoise {
  double miss_rate = 0.0;        // probability a visible object is not reported
  double false_positives = 0.0;  // expected spurious boxes per image (Poisson)
  double box_jitter_px = 0.0;    // std of each box edge [px]
  int min_pixels = 150;          // fewer visible pixels: too occluded to detect
  std::uint64_t seed = 1;
};

class SimulatedDetector final : public Detector {
 public:
  // `labels`: root body id (RgbdFrame::object) -> class label; other ids are not objects.
  SimulatedDetector(std::map<int, std::string> labels, const DetectorNoise& noise);
  void detect(const RgbdFrame& frame, std::vector<Detection>& out) override;

 private:
  // the stages of detect: the objects seen (each missed at miss_rate, its box jittered), then
  // the false positives (a Poisson count of boxes of a random class anywhere)
  void add_true_detections(const RgbdFrame& frame, std::vector<Detection>& out);
  void add_false_positives(const RgbdFrame& frame, std::vector<Detection>& out);
  std::map<int, std::string> labels_;
  DetectorNoise noise_;
  std::mt19937_64 rng_;
};

}  // namespace rg
