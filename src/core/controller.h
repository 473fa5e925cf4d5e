#pragma once
// The controller boundary. Implementations are pure: no I/O, no heap allocation in update(), no
// wall clock; time comes only from RobotState::time.

#include "core/goal.h"
#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"

namespace rg {

class Controller {
 public:
  virtual ~Controller() = default;
  virtual JointCommand update(const RobotState& state, const SensorFrame& sensors,
                              const Goal& goal) = 0;
};

}  // namespace rg
