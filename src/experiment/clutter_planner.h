#pragma once
// The vision planner of the clutter study (Sec. V-B, < 1 Hz): from one RGB-D image and its
// detections, the closest detection's target (vision/target_estimate.h) becomes the Goal the
// reflex controller runs, with the bin as the place location. Wide, low classes (the bowl) are
// grasped from above when clutter.top_down is on (beyond the paper, whose side approach pushes
// the bowl up and away).

#include <string>
#include <vector>

#include "core/goal.h"
#include "experiment/clutter_scene.h"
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
  bool from_above = false;
};

PlannedGrasp plan_clutter_grasp(const RgbdFrame& frame, const std::vector<Detection>& detections,
                                const ClutterConfig& config, const BinGeometry& bin, double shelf_z,
                                int goal_id);

}  // namespace rg
