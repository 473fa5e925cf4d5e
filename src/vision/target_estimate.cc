#include "vision/target_estimate.h"

#include <algorithm>
#include <cmath>

namespace rg {

void trim_depth_tails(std::vector<DepthSample>& samples, double trim) {
  std::sort(samples.begin(), samples.end(), [](const DepthSample& a, const DepthSample& b) {
    if (a.depth != b.depth) return a.depth < b.depth;
    return a.v != b.v ? a.v < b.v : a.u < b.u;
  });
  const auto drop = static_cast<std::size_t>(std::floor(trim * samples.size()));
  if (2 * drop >= samples.size()) {
    samples.clear();
    return;
  }
  samples.erase(samples.end() - drop, samples.end());
  samples.erase(samples.begin(), samples.begin() + drop);
}

TargetEstimate estimate_target(const RgbdFrame& frame, const PixelBox& box, double trim,
                               std::vector<DepthSample>& scratch) {
  TargetEstimate e;
  scratch.clear();
  const CameraIntrinsics& k = frame.intrinsics;
  const int u0 = std::max(box.u0, 0), u1 = std::min(box.u1, k.width - 1);
  const int v0 = std::max(box.v0, 0), v1 = std::min(box.v1, k.height - 1);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const float z = frame.depth[frame.index(u, v)];
      if (z > 0.0f && std::isfinite(z)) scratch.push_back({z, u, v});
    }
  }
  e.pixels = static_cast<int>(scratch.size());
  trim_depth_tails(scratch, trim);
  e.kept = static_cast<int>(scratch.size());
  if (scratch.empty()) return e;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double depth = 0.0;
  for (const DepthSample& s : scratch) {
    sum += back_project(k, frame.pose, s.u, s.v, s.depth);
    depth += s.depth;
  }
  e.point = sum / e.kept;
  e.mean_depth = depth / e.kept;
  e.valid = true;
  return e;
}

int closest_detection(const RgbdFrame& frame, const std::vector<Detection>& detections, double trim,
                      std::vector<TargetEstimate>& estimates) {
  estimates.clear();
  std::vector<DepthSample> scratch;
  int best = -1;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    estimates.push_back(estimate_target(frame, detections[i].box, trim, scratch));
    const TargetEstimate& e = estimates.back();
    if (e.valid && (best < 0 || e.mean_depth < estimates[best].mean_depth)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace rg
