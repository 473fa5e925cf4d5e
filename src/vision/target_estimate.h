#pragma once
// The paper's target from one detection (Sec. V-B): the depth pixels inside its box, the top and
// bottom `trim` fraction of their depth values dropped (background behind the object, occluders
// in front of it), and the mean of the rest back-projected to the world frame.

#include <Eigen/Core>
#include <vector>

#include "render/rgbd_camera.h"
#include "vision/detection.h"

namespace rg {

struct DepthSample {
  float depth = 0.0f;  // [m] along the optical axis
  int u = 0, v = 0;
};

// Sorts `samples` by depth (ties by pixel order, so the result is exact and repeatable) and
// drops floor(trim * n) samples from each end. trim in [0, 0.5).
void trim_depth_tails(std::vector<DepthSample>& samples, double trim);

struct TargetEstimate {
  bool valid = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // [m] world: mean of the kept points
  double mean_depth = 0.0;                          // [m] of the kept points: "how close"
  int pixels = 0;                                   // valid depth pixels in the box
  int kept = 0;                                     // after trimming
};

// `scratch` is reused between calls.
TargetEstimate estimate_target(const RgbdFrame& frame, const PixelBox& box, double trim,
                               std::vector<DepthSample>& scratch);

// Index of the detection whose estimate is closest to the camera, or -1 when none is valid;
// `estimates` receives one estimate per detection.
int closest_detection(const RgbdFrame& frame, const std::vector<Detection>& detections, double trim,
                      std::vector<TargetEstimate>& estimates);

}  // namespace rg
