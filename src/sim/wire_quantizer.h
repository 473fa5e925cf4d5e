#pragma once
// "Sim sees the wire" (scenario key sim.wire_codecs): the simulation's commands and readings make
// the round trip through the CAN codecs of src/wire/ with the default CanConfig (ids, ranges,
// torque constants), so a controller in simulation sees the same fixed-point steps and saturation
// it will see on the robot. Only the pure codecs are used (no transport, no linux/can.h); they are
// their own library, rg_wire, below rg_sim and rg_hw.

#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"
#include "scenario/scenario.h"
#include "wire/can_config.h"
#include "wire/wire_clamps.h"

namespace rg {

class WireQuantizer {
 public:
  explicit WireQuantizer(const Scenario& scenario);

  // What the drives and the board decode from the command CanBackend::write() would send. The
  // fields the encoders saturate are added to `clamps` (one per field per call) when given.
  JointCommand command(const JointCommand& c, hw::ClampCounts* clamps = nullptr) const;
  // What CanBackend::read() would decode from the replies to this state (the timestamp and the
  // sample's validity flags travel unchanged).
  void state(RobotState& state, SensorFrame& sensors) const;

  const hw::CanConfig& config() const { return config_; }

 private:
  hw::CanConfig config_;
};

}  // namespace rg
