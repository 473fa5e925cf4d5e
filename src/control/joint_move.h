#pragma once
// A minimum-jerk move of the arm in joint space between two configurations: the transit to a
// pre-grasp and the move home between attempts. Interpolating joint angles stays inside the joint
// limits when both ends are, and never passes the shoulder's axis the way a Cartesian line can
// (where a horizontal palm is out of reach or reached only with the elbow swung low).

#include "control/arm_kinematics.h"

namespace rg {

class JointMove {
 public:
  JointMove() = default;
  // from q0 to q1, no joint above speed_fraction of ArmGeometry::qd_max, at least min_duration
  JointMove(const ArmGeometry& arm, const ArmVector& q0, const ArmVector& q1, double speed_fraction,
            double min_duration = 0.5);
  double duration() const { return duration_; }  // [s]
  // position and velocity at t [s] from the start (held at the ends)
  void sample(double t, ArmVector& q, ArmVector& qd) const;

 private:
  ArmVector q0_ = ArmVector::Zero(), dq_ = ArmVector::Zero();
  double duration_ = 0.0;
};

}  // namespace rg
