#pragma once
// The vision planner of the clutter study (Sec. V-B, < 1 Hz): from one RGB-D image and its
// detections, the closest detection's target (vision/target_estimate.h) becomes the Goal the
// reflex controller runs, with the bin as the place location. Wide, low classes (the bowl) are
// grasped from above when clutter.top_down is on (beyond the paper, whose side approach pushes
// the bowl up and away).

#include <string>
#include <vector>

#include "core/goal.h"
#include "study/clutter_scene.h"
#include "vision/detection.h"
#include "vision/target_estimate.h"

namespace rg {

// The nominal size of a class, as a planner that knows its objects would: used only to choose
// the open hand of the from-above grasp and its height.
struct ClassShape {
  double radius = 0.035;  // [m] widest horizontal radius
  double height = 0.10;   // [m]
};
ClassShape class_shape(const std::string& label);

struct PlannedGrasp {
  bool valid = false;
  int detection = -1;  // index into the detections
  Goal goal;
  TargetEstimate estimate;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // [m] refined centre (see below)
  bool from_above = false;
};

// The paper sends the trimmed mean, which lies on the object's visible surface (towards the
// camera and up). With clutter.centre_from_top the planner instead takes x, y from the centroid
// of the object's top surface (its kept points within 3 mm of the highest, near the mean) and z
// half way between that top and the shelf surface `shelf_z` [m]: a centre a horizontal grasp can
// aim at, also for an object lying on its side (a class height would put it below the shelf).
Eigen::Vector3d centre_from_top(const RgbdFrame& frame, const PixelBox& box,
                                const TargetEstimate& estimate, const ClassShape& shape,
                                double shelf_z);

// The highest object top [m] (as centre_from_top finds a top) over every detection whose
// estimate is valid, at least shelf_z: the planner's Goal::transit_clear_z, less its margin.
double highest_top(const RgbdFrame& frame, const std::vector<Detection>& detections,
                   const std::vector<TargetEstimate>& estimates, double shelf_z);

// [m] world x, y the carried object's centre passes on its way from `target` to `place`
// (Goal::carry_via): `radius` plus a margin in front of the shelf's front edge, where its straight
// line crosses that plane, kept as far inside the side walls; NaN, NaN when the target is not
// behind that plane.
std::array<double, 2> shelf_exit(const std::array<double, 3>& target,
                                 const std::array<double, 3>& place, double radius,
                                 const ShelfGeometry& shelf);

PlannedGrasp plan_clutter_grasp(const RgbdFrame& frame, const std::vector<Detection>& detections,
                                const ClutterConfig& config, const BinGeometry& bin,
                                const ShelfGeometry& shelf, int goal_id);

}  // namespace rg
