#pragma once
// The last N ticks of a control loop (state, sensors, command), kept so that a run that ends in
// an error can say what led up to it (as libfranka attaches its last records to a control
// exception). Fixed capacity, allocated up front: push() never allocates.

#include <string>
#include <vector>

#include "core/joint_command.h"
#include "core/robot_state.h"
#include "core/sensor_frame.h"

namespace rg {

struct LoopRecord {
  RobotState state;
  SensorFrame sensors;
  JointCommand command;
};

class LoopRecordRing {
 public:
  explicit LoopRecordRing(int capacity);

  void push(const RobotState& state, const SensorFrame& sensors, const JointCommand& command);
  void clear() { size_ = next_ = 0; }

  int capacity() const { return static_cast<int>(records_.size()); }
  int size() const { return size_; }
  // i = 0 is the oldest record kept
  const LoopRecord& operator[](int i) const;

  // One CSV row per record, oldest first, with a header naming every column. Throws
  // rg::IoError when `path` cannot be written; written atomically (core/atomic_file.h).
  void write_csv(const std::string& path) const;

 private:
  std::vector<LoopRecord> records_;
  int size_ = 0, next_ = 0;
};

}  // namespace rg
