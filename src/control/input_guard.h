#pragma once
// The controller's input boundary: what a backend measured, made safe to compute with. A reading
// that is not a number (NaN, ±inf) or cannot be physical (a negative distance) is replaced by the
// last good one; finite readings are kept, clamped only to generous physical bounds so that huge
// values cannot overflow the controller's arithmetic; time never goes backwards (a repeated or
// earlier stamp holds the latest). Plausible inputs pass unchanged, bit for bit.
// Pure, no allocation.

#include "control/platform_geometry.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"

namespace rg {

class InputGuard {
 public:
  explicit InputGuard(const PlatformGeometry& geometry) : geometry_(geometry) { reset(); }

  // Forget the history: the next inputs' bad fields fall back to zero (and max range).
  void reset();
  const RobotState& state(const RobotState& measured);
  const SensorFrame& sensors(const SensorFrame& measured);

  // bounds of the finite readings kept as they are
  static constexpr double kJointMargin = 0.5;   // [rad] beyond the joint limits
  static constexpr double kRateFactor = 10.0;   // x the joint speed and torque limits
  static constexpr double kMaxDistance = 10.0;  // [m] ToF (the sensors read 0.2 at most)
  static constexpr double kMaxForce = 1e4;      // [N] per fingertip force component

 private:
  PlatformGeometry geometry_;
  bool have_state_ = false;
  RobotState state_{};
  SensorFrame sensors_{};
};

}  // namespace rg
