#include "experiment/clutter_planner.h"

#include <sstream>

namespace rg {
namespace {

constexpr double kOpenMargin = 0.008;     // [m] between the open tips/palm and the object
constexpr double kPlaceClearance = 0.01;  // [m] the object is let go this far above the bin

bool listed(const std::string& csv, const std::string& label) {
  std::stringstream in(csv);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item == label) return true;
  }
  return false;
}

}  // namespace

ClassShape class_shape(const std::string& label) {
  // models/objects/*.xml
  if (label == "cup") return {0.0325, 0.110};
  if (label == "can") return {0.033, 0.122};
  if (label == "apple") return {0.040, 0.080};
  if (label == "coffee") return {0.054, 0.150};
  if (label == "bowl") return {0.0756, 0.060};
  return {};
}

PlannedGrasp plan_clutter_grasp(const RgbdFrame& frame, const std::vector<Detection>& detections,
                                const ClutterConfig& config, const BinGeometry& bin, double shelf_z,
                                int goal_id) {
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
  const Eigen::Vector3d& p = plan.estimate.point;
  g.target = {p.x(), p.y(), p.z()};
  plan.from_above = config.top_down && listed(config.top_down_classes, d.label);
  if (plan.from_above) {
    const ClassShape shape = class_shape(d.label);
    g.approach = GraspApproach::kFromAbove;
    g.palm_depth = shape.radius + kOpenMargin;
    g.open_gap = 2.0 * (shape.radius + kOpenMargin);
    g.target[2] = shelf_z + shape.height - config.top_down_depth;
  }
  // the grasped point goes to the bin centre at the height it had above the shelf
  g.place = {bin.x, bin.y, bin.bottom_z + (g.target[2] - shelf_z) + kPlaceClearance};
  return plan;
}

}  // namespace rg
