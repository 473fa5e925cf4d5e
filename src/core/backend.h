#pragma once
// The hardware boundary: the same interface for the MuJoCo simulation (src/sim) and the CAN bus
// (hw/). Lifecycle as ros2_control: configured (connected, unpowered) -> active (motors on).

#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"
#include "core/status.h"

namespace rg {

class Backend {
 public:
  virtual ~Backend() = default;

  // Connect and check the robot answers; may throw rg::ConfigError (before the loop only).
  virtual void configure() = 0;
  // Power on / enter motor mode. Throws rg::ConfigError on failure.
  virtual void activate() = 0;
  // Damp, then power off. Safe to call in any state, more than once.
  virtual void deactivate() = 0;

  // The loop: read -> (controller) -> write. Never throw.
  virtual Status read(RobotState& state, SensorFrame& sensors) = 0;
  virtual Status write(const JointCommand& command) = 0;

  // [s] the backend's clock (simulated time in sim, monotonic time on hardware).
  virtual double now() const = 0;
};

}  // namespace rg
