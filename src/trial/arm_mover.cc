#include "trial/arm_mover.h"

#include <cmath>

#include "control/arm_reach.h"
#include "control/finger_ik.h"
#include "control/joint_move.h"
#include "core/control_loop.h"

namespace rg {
namespace {

// The hand held open at `open` with the controller's finger gains: every command of a move.
void open_hand(const std::array<FingerVector, 2>& open, const FingerGains& gains,
               JointCommand& cmd) {
  for (Finger f : {kLeft, kRight}) {
    for (int j = 0; j < kFingerJointsPerFinger; ++j) {
      const double kp = j == kAbd ? gains.kp_abd : gains.kp_flex;
      cmd.finger[f * kFingerJointsPerFinger + j] = {open[f][j], 0.0, kp, gains.kd, 0.0};
    }
  }
}

// The palm along a Cartesian path from t0 [s], the hand open: a move as a Controller.
class PathFollower final : public Controller {
 public:
  PathFollower(ArmTracker& tracker, const CartesianTrajectory& path, double t0,
               const std::array<FingerVector, 2>& open, const FingerGains& gains, int& held)
      : tracker_(tracker),
        path_(path),
        t0_(t0),
        last_(t0),
        open_(open),
        gains_(gains),
        held_(held) {}
  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    JointCommand cmd;
    if (!tracker_.track(path_.sample(state.time - t0_), state.arm_q, {}, state.time - last_, cmd))
      ++held_;
    last_ = state.time;
    open_hand(open_, gains_, cmd);
    return cmd;
  }

 private:
  ArmTracker& tracker_;
  const CartesianTrajectory& path_;
  double t0_, last_;
  const std::array<FingerVector, 2>& open_;
  const FingerGains& gains_;
  int& held_;
};

// The arm along a joint-space move from t0 [s], the hand open.
class JointFollower final : public Controller {
 public:
  JointFollower(ArmTracker& tracker, const JointMove& move, double t0,
                const std::array<FingerVector, 2>& open, const FingerGains& gains)
      : tracker_(tracker), move_(move), t0_(t0), open_(open), gains_(gains) {}
  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    ArmVector q, qd;
    move_.sample(state.time - t0_, q, qd);
    JointCommand cmd;
    tracker_.track_joints(q, qd, state.arm_q, {}, cmd);
    open_hand(open_, gains_, cmd);
    return cmd;
  }

 private:
  ArmTracker& tracker_;
  const JointMove& move_;
  double t0_;
  const std::array<FingerVector, 2>& open_;
  const FingerGains& gains_;
};

// Runs `controller` until the simulated time reaches `end` [s] (the caller's state is the
// backend's latest read); false on a fault.
bool run_until(Backend& backend, Controller& controller, double end, RobotState& state,
               SensorFrame& sensors) {
  LoopHooks hooks;
  hooks.stop = [end](const RobotState& now, const SensorFrame&) { return now.time >= end - 1e-9; };
  NoPacing simulated_time;
  ControlLoop loop(backend, controller, simulated_time);
  return loop.run(Goal{}, state, sensors, hooks, LoopStart::kStateFresh).status == Status::kOk;
}

}  // namespace

ArmMover::ArmMover(const GraspControllerConfig& config, const PlatformGeometry& geometry)
    : config_(config), geometry_(geometry), tracker_(geometry.arm, config.arm, config.swivel) {
  for (Finger f : {kLeft, kRight}) {
    const TipTarget& t = config.nominal_tip;
    open_[f] =
        solve_finger_ik_within_limits(geometry.finger, f, t.x, finger_side(f) * t.y, t.heading).q;
  }
}

bool ArmMover::hold(Backend& backend, double duration, RobotState& state, SensorFrame& sensors) {
  const FramePose palm = palm_pose(geometry_.arm, to_arm_vector(state.arm_q));
  CartesianTrajectory path({palm.p, std::atan2(palm.R(1, 0), palm.R(0, 0))});
  int held = 0;
  return run(backend, path, duration, state, sensors, held);
}

bool ArmMover::move(Backend& backend, const Eigen::Vector3d& goal, double yaw,
                    const ArmVector& goal_q, double settle, RobotState& state, SensorFrame& sensors,
                    int& held, bool& reachable) {
  const FramePose palm = palm_pose(geometry_.arm, to_arm_vector(state.arm_q));
  tracker_.reset(state.arm_q);
  // straight there, or through a point in front of the shoulder when the straight line
  // passes the arm's own axis (out of reach at the shoulder's height)
  CartesianTrajectory path, fitted;
  TrajectoryReach reach;
  for (bool via_front : {false, true}) {
    path.reset({palm.p, std::atan2(palm.R(1, 0), palm.R(0, 0))});
    if (palm.p.z() < goal.z() - 0.01) {
      path.add({Eigen::Vector3d(palm.p.x(), palm.p.y(), goal.z()), path.start().yaw}, 0.0,
               config_.task.transport);
    }
    if (via_front) {
      path.add({front_of_shoulder(palm.p, goal, goal.z()), yaw}, 0.0, config_.task.transport);
    }
    path.add({goal, yaw}, 0.0, config_.task.transport);
    fitted = fit_joint_speeds(geometry_.arm, path, config_.control_period,
                              tracker_.swivel_selector(), config_.arm_speed_fraction, reach);
    if (reach.reachable) break;
  }
  reachable = reach.reachable;
  if (reachable) {
    // then into the home configuration itself: the same palm pose at another swivel would
    // leave the elbow in the camera's view
    return run(backend, fitted, fitted.duration(), state, sensors, held) &&
           move_joints(backend, goal_q, settle, state, sensors);
  }
  // first up out of the shelf where that much is reachable (a joint-space move from inside it
  // would sweep the hand through the objects), then in joint space
  if (palm.p.z() < goal.z() - 0.01) {
    CartesianTrajectory up({palm.p, std::atan2(palm.R(1, 0), palm.R(0, 0))});
    up.add({Eigen::Vector3d(palm.p.x(), palm.p.y(), goal.z()), up.start().yaw}, 0.0,
           config_.task.transport);
    TrajectoryReach up_reach;
    const CartesianTrajectory lift =
        fit_joint_speeds(geometry_.arm, up, config_.control_period, tracker_.swivel_selector(),
                         config_.arm_speed_fraction, up_reach);
    if (up_reach.reachable && !run(backend, lift, lift.duration(), state, sensors, held)) {
      return false;
    }
  }
  return move_joints(backend, goal_q, settle, state, sensors);
}

bool ArmMover::move_joints(Backend& backend, const ArmVector& q_goal, double settle,
                           RobotState& state, SensorFrame& sensors) {
  const JointMove move(geometry_.arm, to_arm_vector(state.arm_q), q_goal,
                       config_.arm_speed_fraction);
  JointFollower follower(tracker_, move, state.time, open_, config_.finger);
  if (!run_until(backend, follower, state.time + move.duration() + settle, state, sensors)) {
    return false;
  }
  tracker_.reset(state.arm_q);
  return true;
}

bool ArmMover::run(Backend& backend, const CartesianTrajectory& path, double duration,
                   RobotState& state, SensorFrame& sensors, int& held) {
  tracker_.reset(state.arm_q);
  PathFollower follower(tracker_, path, state.time, open_, config_.finger, held);
  return run_until(backend, follower, state.time + duration, state, sensors);
}

}  // namespace rg
