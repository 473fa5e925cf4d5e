#include "hw/can_config.h"

#include <algorithm>
#include <cstdio>

namespace rg::hw {

CanConfig default_can_config(const Scenario& scenario) {
  CanConfig c;
  for (int i = 0; i < kArmJoints; ++i) {
    MotorConfig& m = c.motors[i];
    m.id = static_cast<std::uint32_t>(i + 1);
    // the drive's kd field must carry the scenario's joint damping (DESIGN.md's 0..5 N m s/rad
    // default is below j1-j4's 12, 12, 6, 6): the firmware range is configurable per drive
    m.ranges.kd.max = std::max(m.ranges.kd.max, scenario.arm.kd[i]);
  }
  c.loop_hz = scenario.rates.controller_hz;
  return c;
}

std::string device_name(const CanConfig& config, int device) {
  char buf[64];
  if (device < kArmJoints) {
    std::snprintf(buf, sizeof(buf), "motor j%d (CAN id %u)", device + 1,
                  static_cast<unsigned>(config.motors[device].id));
  } else {
    std::snprintf(buf, sizeof(buf), "gripper board (CAN id 0x%X)",
                  static_cast<unsigned>(config.gripper.state_id));
  }
  return buf;
}

MotorCommand joint_to_motor(const JointTarget& t, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  // kp, kd scale with n^2: tau_joint = n tau_motor and (p_des - p) = n (q_des - q)
  return {n * (t.q_des - m.offset), n * t.qd_des, t.kp / (n * n), t.kd / (n * n), t.tau_ff / n};
}

JointTarget motor_to_joint(const MotorCommand& c, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  return {c.p / n + m.offset, c.v / n, c.kp * n * n, c.kd * n * n, c.t * n};
}

JointReading reply_to_joint(const MotorReply& r, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  return {r.p / n + m.offset, r.v / n, r.i * m.kt * m.gear_ratio * n};
}

MotorReply joint_to_reply(const JointReading& j, const MotorConfig& m) {
  const double n = m.direction * m.transmission;
  MotorReply r;
  r.id = static_cast<std::uint8_t>(m.id);
  r.p = n * (j.q - m.offset);
  r.v = n * j.qd;
  r.i = j.tau / (n * m.kt * m.gear_ratio);
  return r;
}

}  // namespace rg::hw
