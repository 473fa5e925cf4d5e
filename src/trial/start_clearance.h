#pragma once
// Whether a grid cell is a grasp trial at all. A trial starts with the hand open at its start pose
// (the pre-grasp, task.start_at_pregrasp), as if the arm had come in from behind along the
// approach line. A cup that stands where the hand has already been, or between its open fingers,
// is not displaced "further and further from the nominal grasp location" (Sec. V-A): the hand
// would have knocked it on the way in, or it is inside the hand before the reflexes act. Such a
// cell is not run; the study counts it and draws it hatched ("inside the hand at the start").
//
// Decided from the model's geometry before the trial, with the object at its cell:
//   - swept from behind: the object, moved forward along the approach heading from its cell (the
//     hand moving back along the line it came in on, seen from the hand), touches a robot geom
//     (MuJoCo's own collision of the start configuration, arm and hand);
//   - inside the open hand: its footprint meets the rectangle between the palm's face, the open
//     fingertips' front and the two fingertip centres, at the hand's height.

#include <mujoco/mujoco.h>

#include <array>

#include "control/grasp_controller_config.h"
#include "core/joint_layout.h"
#include "scenario/scenario.h"
#include "sim/platform_map.h"

namespace rg {

class StartClearance {
 public:
  // `start_q`: the arm at the trial's start (GraspTrialRunner::start_q()). One per thread: it owns
  // an mjData.
  StartClearance(const mjModel* model, const Scenario& scenario,
                 const std::array<double, kArmJoints>& start_q);
  ~StartClearance();
  StartClearance(const StartClearance&) = delete;
  StartClearance& operator=(const StartClearance&) = delete;

  // true: the object displaced by `offset` [m] from the nominal location is inside the hand of
  // `kind` (in its nominal open pose) at the start, or in the way the hand came in
  bool inside_hand(ControllerKind kind, const std::array<double, 2>& offset);

 private:
  void place(double x, double y);
  bool touches_robot();

  const mjModel* m_;
  mjData* d_;
  PlatformMap map_;
  Scenario s_;
  std::array<double, kArmJoints> start_q_;
  int object_body_ = -1;
  int object_qpos_ = -1;
};

}  // namespace rg
