// A drive's reply torque wraps when the true torque passes its field's end (pack_reply has no
// clamp), and only then: the drive's current is held within +-I_MAX (bgkatz/motorcontrol,
// field_weaken() in foc.c), so a jump whose implied torque no current can make is a real step,
// such as the one a late command after a host stall gives.

#include <gtest/gtest.h>

#include "wire/can_config.h"

namespace rg::hw {
namespace {

// the lab's drives (test/support/lab_drives.h): I_MAX 40 A, KT 0.091 N m/A, GR 6 = 21.84 N m
MotorConfig lab_drive(DriveFirmware firmware) {
  MotorConfig m;
  m.firmware = firmware;
  m.flash = {40.0, 0.091, 6.0, 5.0};
  m.ranges = motor_ranges(firmware, m.flash);
  return m;
}

TEST(ReplyTorqueWrap, PastEitherEndOfTheFieldIsAWrap) {
  const MotorConfig m = lab_drive(DriveFirmware::k63b3d11);  // reply field +-21.84 N m
  ASSERT_NEAR(m.ranges.t_reply.max, 21.84, 1e-3);
  // +22.0 (past the top) is packed as -21.69, -22.0 as +21.69
  EXPECT_TRUE(reply_torque_wrapped(21.69, -21.69, m));
  EXPECT_TRUE(reply_torque_wrapped(-21.69, 21.69, m));
  // up to 10 % past I_MAX*KT*GR: +24.0 reads -19.68
  EXPECT_TRUE(reply_torque_wrapped(21.0, 24.0 - 43.68, m));
}

TEST(ReplyTorqueWrap, AStepNoCurrentCanWrapToIsAMeasurement) {
  const MotorConfig m = lab_drive(DriveFirmware::k63b3d11);
  // seen on a loaded host: j2 from -9.77 to +14.06 N m in one reply (a late command moved the
  // setpoint on); as a wrap it would be -29.62 N m, past what 40 A can make
  EXPECT_FALSE(reply_torque_wrapped(-9.77, 14.06, m));
  EXPECT_FALSE(reply_torque_wrapped(14.06, -9.77, m));
  EXPECT_FALSE(reply_torque_wrapped(0.0, 21.0, m));  // less than half the field: a step
}

TEST(ReplyTorqueWrap, TheLabsFirmwareWrapsItsPeakTorqueTheSameWay) {
  // 08bfade's 7-byte reply carries the peak torque over (I_MAX + SENSE_BUFFER)*KT*GR, SENSE_BUFFER
  // 0 at that commit: the same +-21.84 N m field and the same rule
  const MotorConfig m = lab_drive(DriveFirmware::k08bfade);
  ASSERT_NEAR(m.ranges.t_reply.max, 21.84, 1e-3);
  EXPECT_TRUE(reply_torque_wrapped(21.7, -21.69, m));
  EXPECT_FALSE(reply_torque_wrapped(-9.77, 14.06, m));
}

}  // namespace
}  // namespace rg::hw
