#pragma once
// Turns a Cartesian palm sample (position, velocity, yaw; gripper horizontal) into the arm's
// joint targets of eq. (1): q_des from the analytic IK at the swivel arm_swivel.h chooses, qd_des
// its time derivative along the sample's velocity, and the gravity torques as tau_ff. When no
// swivel reaches the sample (out of reach, a joint limit) the last good target is held, so the
// arm never receives a jump, and the hold is counted: the caller reports it. Pure and
// allocation-free.

#include <array>

#include "control/arm_swivel.h"
#include "control/cartesian_trajectory.h"
#include "control/gravity_compensation.h"
#include "core/joint_command.h"

namespace rg {

struct ArmGains {
  std::array<double, kArmJoints> kp = {300, 300, 150, 150, 30, 30, 20};  // [N m/rad]
  std::array<double, kArmJoints> kd = {12, 12, 6, 6, 1.0, 1.0, 0.6};     // [N m s/rad]
  bool gravity_compensation = true;
};

class ArmTracker {
 public:
  explicit ArmTracker(const ArmGeometry& arm, const ArmGains& gains,
                      const SwivelPolicy& swivel = {})
      : arm_(arm), gains_(gains), swivel_(swivel) {}

  // Fills command.arm for the palm sample; `q` is the measured arm position (for gravity
  // torques), `payload` a grasped object, dt [s] the time since the last call (0 on the first).
  // Returns false when no swivel reached the sample and the last target was held.
  bool track(const CartesianSample& palm, const std::array<double, kArmJoints>& q,
             const ArmPayload& payload, double dt, JointCommand& command);
  // Fills command.arm for a joint-space target (q_des, qd_des), with the same gains and gravity
  // torques: a move between two configurations where no Cartesian line is reachable.
  void track_joints(const ArmVector& q_des, const ArmVector& qd_des,
                    const std::array<double, kArmJoints>& q, const ArmPayload& payload,
                    JointCommand& command);
  // Forget the last target (a new run); the next failing IK then holds the measured pose q, and
  // the swivel starts from q's.
  void reset(const std::array<double, kArmJoints>& q) {
    has_last_ = false;
    swivel_.reset(arm_swivel(arm_, to_arm_vector(q)));
    held_ = 0;
  }
  ArmIkStatus last_status() const { return last_status_; }
  int held() const { return held_; }                    // samples held since reset
  int swivel_jumps() const { return swivel_.jumps(); }  // swivel steps above its rate limit
  double swivel() const { return swivel_.swivel(); }    // [rad]
  const SwivelSelector& swivel_selector() const { return swivel_; }

 private:
  void write(const ArmVector& q_des, const ArmVector& qd_des,
             const std::array<double, kArmJoints>& q, const ArmPayload& payload,
             JointCommand& command) const;

  ArmGeometry arm_;
  ArmGains gains_;
  SwivelSelector swivel_;
  ArmVector last_q_ = ArmVector::Zero();
  bool has_last_ = false;
  int held_ = 0;
  ArmIkStatus last_status_ = ArmIkStatus::kOk;
};

}  // namespace rg
