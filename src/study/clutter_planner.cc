#include "study/clutter_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rg {
namespace {

constexpr double kOpenMargin = 0.008;     // [m] between the open tips/palm and the object
constexpr double kPlaceClearance = 0.01;  // [m] the object is let go this far above the bin
constexpr double kTopBand = 0.003;  // [m] points this close to the highest are the top surface
constexpr double kTopPercentile = 0.98;
constexpr double kClearMargin = 0.03;  // [m] the hand's transit over the highest object top

}  // namespace

namespace {

// the object's own points in its box: near the trimmed mean (neighbours and the shelf's walls
// in the box lie farther off), and the height of its top among them (a high percentile, so a
// stem or a stray pixel does not count); false when the box holds none
bool object_points(const RgbdFrame& frame, const PixelBox& box, const TargetEstimate& estimate,
                   const ClassShape& shape, std::vector<Eigen::Vector3d>& points, double& top) {
  const CameraIntrinsics& k = frame.intrinsics;
  const double reach = std::hypot(shape.radius, 0.5 * shape.height) + 0.03;
  points.clear();
  std::vector<double> heights;
  for (int v = std::max(box.v0, 0); v <= std::min(box.v1, k.height - 1); ++v) {
    for (int u = std::max(box.u0, 0); u <= std::min(box.u1, k.width - 1); ++u) {
      const float z = frame.depth[frame.index(u, v)];
      if (!(z > 0.0f)) continue;
      const Eigen::Vector3d p = back_project(k, frame.pose, u, v, z);
      if ((p - estimate.point).norm() > reach) continue;
      points.push_back(p);
      heights.push_back(p.z());
    }
  }
  if (points.empty()) return false;
  auto nth = heights.begin() + static_cast<long>(kTopPercentile * (heights.size() - 1));
  std::nth_element(heights.begin(), nth, heights.end());
  top = *nth;
  return true;
}

}  // namespace

Eigen::Vector3d centre_from_top(const RgbdFrame& frame, const PixelBox& box,
                                const TargetEstimate& estimate, const ClassShape& shape,
                                double shelf_z) {
  std::vector<Eigen::Vector3d> points;
  double top = 0.0;
  if (!object_points(frame, box, estimate, shape, points, top)) return estimate.point;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const Eigen::Vector3d& p : points) {
    if (p.z() < top - kTopBand) continue;
    sum += p;
    ++n;
  }
  Eigen::Vector3d c = sum / n;
  c.z() = 0.5 * (top + shelf_z);
  return c;
}

double highest_top(const RgbdFrame& frame, const std::vector<Detection>& detections,
                   const std::vector<TargetEstimate>& estimates, double shelf_z) {
  double highest = shelf_z;
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < detections.size() && i < estimates.size(); ++i) {
    double top = 0.0;
    if (!estimates[i].valid) continue;
    if (object_points(frame, detections[i].box, estimates[i], class_shape(detections[i].label),
                      points, top)) {
      highest = std::max(highest, top);
    }
  }
  return highest;
}

ClassShape class_shape(const std::string& label) {
  // models/objects/*.xml
  if (label == "cup") return {0.0325, 0.110};
  if (label == "can") return {0.033, 0.122};
  if (label == "apple") return {0.040, 0.080};
  if (label == "coffee") return {0.054, 0.150};
  if (label == "bowl") return {0.0756, 0.060};
  return {};
}

std::array<double, 2> shelf_exit(const std::array<double, 3>& target,
                                 const std::array<double, 3>& place, double radius,
                                 const ShelfGeometry& shelf) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double x = shelf.front_x - radius - kClearMargin;
  if (target[0] <= x || place[0] >= x) return {nan, nan};
  const double t = (target[0] - x) / (target[0] - place[0]);
  const double inside = shelf.half_width - radius - kClearMargin;
  return {x, std::clamp(target[1] + t * (place[1] - target[1]), -inside, inside)};
}

PlannedGrasp plan_clutter_grasp(const RgbdFrame& frame, const std::vector<Detection>& detections,
                                const ClutterConfig& config, const BinGeometry& bin,
                                const ShelfGeometry& shelf, int goal_id) {
  const double shelf_z = shelf.surface_z;
  PlannedGrasp plan;
  std::vector<TargetEstimate> estimates;
  plan.detection = closest_detection(frame, detections, config.depth_trim, estimates);
  if (plan.detection < 0) return plan;
  plan.valid = true;
  plan.estimate = estimates[plan.detection];
  const Detection& d = detections[plan.detection];
  Goal& g = plan.goal;
  g.id = goal_id;
  g.approach_yaw = 0.0;  // the gripper stays horizontal, facing into the shelf
  plan.centre = plan.estimate.point;
  if (config.centre_from_top) {
    plan.centre = centre_from_top(frame, d.box, plan.estimate, class_shape(d.label), shelf_z);
  }
  const Eigen::Vector3d& p = plan.centre;
  g.target = {p.x(), p.y(), p.z()};
  plan.from_above = config.top_down && [&] {
    const auto& classes = config.top_down_classes;
    return std::find(classes.begin(), classes.end(), d.label) != classes.end();
  }();
  if (plan.from_above) {
    const ClassShape shape = class_shape(d.label);
    g.approach = GraspApproach::kFromAbove;
    g.palm_depth = shape.radius + kOpenMargin;
    g.open_gap = 2.0 * (shape.radius + kOpenMargin);
    g.target[2] = shelf_z + shape.height - config.top_down_depth;
  }
  // the arm may swing to the approach over every detected object, not through them
  g.transit_clear_z = highest_top(frame, detections, estimates, shelf_z) + kClearMargin;
  // and carries the object with its bottom (on the shelf now) over them
  g.carry_clear_z = g.transit_clear_z + (g.target[2] - shelf_z);
  // the grasped point goes to the bin centre at the height it had above the shelf
  g.place = {bin.x, bin.y, bin.bottom_z + (g.target[2] - shelf_z) + kPlaceClearance};
  // out of the shelf's opening before it swings to the bin
  g.carry_via = shelf_exit(g.target, g.place, class_shape(d.label).radius, shelf);
  return plan;
}

}  // namespace rg
