#include "core/control_loop.h"

namespace rg {

ControlLoop::ControlLoop(Backend& backend, Controller& controller, LoopPacing& pacing,
                         int record_capacity)
    : backend_(backend), controller_(controller), pacing_(pacing), records_(record_capacity) {}

LoopEnd ControlLoop::run(const Goal& goal, RobotState& state, SensorFrame& sensors,
                         const LoopHooks& hooks, LoopStart start) {
  LoopEnd end;
  if (start == LoopStart::kRead) {
    pacing_.wait();
    end.status = backend_.read(state, sensors);
  }
  while (end.status == Status::kOk) {
    if (hooks.stop && hooks.stop(state, sensors)) break;
    const JointCommand command = controller_.update(state, sensors, goal);
    records_.push(state, sensors, command);
    if (hooks.observe) hooks.observe(state, sensors, command);
    end.status = backend_.write(command);
    if (end.status != Status::kOk) break;
    ++end.ticks;
    pacing_.wait();
    end.status = backend_.read(state, sensors);
  }
  return end;
}

}  // namespace rg
