#pragma once
// The detector boundary of the vision planner: one RGB-D image in, labelled boxes out. The
// simulated detector (simulated_detector.h) implements it from the renderer's segmentation; a
// real network (YOLOv7 in the paper) replaces it behind the same interface.

#include <vector>

#include "render/rgbd_camera.h"
#include "vision/detection.h"

namespace rg {

class Detector {
 public:
  virtual ~Detector() = default;
  // Replaces `out` with the detections in `frame`.
  virtual void detect(const RgbdFrame& frame, std::vector<Detection>& out) = 0;
};

}  // namespace rg
