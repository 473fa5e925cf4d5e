#pragma once
// The clutter episode's arm between attempts: holds the hand open and moves the arm to the
// camera-clear pose before each picture (the paper's grasps start about 35 cm from the objects,
// out of the camera's view). Its moves run on the one control loop (core/control_loop.h) in
// simulated time.

#include <Eigen/Core>
#include <array>

#include "control/arm_tracker.h"
#include "control/grasp_controller_config.h"
#include "control/platform_geometry.h"
#include "core/backend.h"

namespace rg {

class ArmMover {
 public:
  ArmMover(const GraspControllerConfig& config, const PlatformGeometry& geometry);

  // Simulates `duration` holding the palm where it is; false on a fault.
  bool hold(Backend& backend, double duration, RobotState& state, SensorFrame& sensors);
  // Moves the palm to `goal` (yaw [rad]) on a minimum-jerk line, first up to the goal's height
  // when the palm is below it (it leaves the shelf upwards), then holds for `settle` [s]. The
  // path is checked before it runs; when the arm cannot follow all of it (`reachable` false),
  // the palm goes up (where it can) and the arm moves in joint space to `goal_q`, the goal's
  // configuration, so the next attempt starts from the same wrist branch. `held` counts the ticks
  // that held the last target. False on a fault.
  bool move(Backend& backend, const Eigen::Vector3d& goal, double yaw, const ArmVector& goal_q,
            double settle, RobotState& state, SensorFrame& sensors, int& held, bool& reachable);

  // both fingers' joints in the controller's nominal (open) tip pose, left first
  const std::array<FingerVector, 2>& open() const { return open_; }

 private:
  // A minimum-jerk joint-space move to q_goal (control/joint_move.h), then `settle` [s].
  bool move_joints(Backend& backend, const ArmVector& q_goal, double settle, RobotState& state,
                   SensorFrame& sensors);
  // Follows the palm path for `duration` [s] from now; `held` counts the held ticks.
  bool run(Backend& backend, const CartesianTrajectory& path, double duration, RobotState& state,
           SensorFrame& sensors, int& held);

  GraspControllerConfig config_;
  PlatformGeometry geometry_;
  ArmTracker tracker_;
  std::array<FingerVector, 2> open_{};
};

}  // namespace rg
