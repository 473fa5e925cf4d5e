#pragma once
// The one control loop, for the simulation and the robot alike (as ros2_control's node):
// every tick reads the backend, updates the controller and writes its command, paced by the
// loop's LoopPacing (none in simulated time, absolute deadlines on hardware). What a caller needs
// per tick comes in through hooks; the last ticks are kept in a LoopRecordRing for the error
// report.
//
//   [read]  -> stop? -> update -> record -> observe -> write -> pace -> read -> stop? -> ...
//
// The first read is skipped when the caller's state is already fresh (an episode that moved the
// arm with its own commands just before).

#include <cstdint>
#include <functional>

#include "core/backend.h"
#include "core/controller.h"
#include "core/goal.h"
#include "core/loop_pacing.h"
#include "core/loop_record_ring.h"

namespace rg {

struct LoopHooks {
  // After every read, before the update: true ends the run (time limit, settled, fell over).
  std::function<bool(const RobotState&, const SensorFrame&)> stop;
  // After the update, before the write: the backend still holds the state the controller has
  // just decided on.
  std::function<void(const RobotState&, const SensorFrame&, const JointCommand&)> observe;
};

enum class LoopStart {
  kRead,        // read the backend first
  kStateFresh,  // the caller's state and sensors are the backend's latest read
};

struct LoopEnd {
  Status status = Status::kOk;  // kOk: the stop hook ended it; else the read/write that did
  std::uint64_t ticks = 0;      // commands written
};

class ControlLoop {
 public:
  // `record_capacity` last ticks are kept (0: none, as in the studies' many trials).
  ControlLoop(Backend& backend, Controller& controller, LoopPacing& pacing,
              int record_capacity = 0);

  // Runs until the stop hook says so or the backend reports anything but kOk. `state` and
  // `sensors` hold the last read afterwards.
  LoopEnd run(const Goal& goal, RobotState& state, SensorFrame& sensors, const LoopHooks& hooks,
              LoopStart start = LoopStart::kRead);

  const LoopRecordRing& records() const { return records_; }

 private:
  Backend& backend_;
  Controller& controller_;
  LoopPacing& pacing_;
  LoopRecordRing records_;
};

}  // namespace rg
