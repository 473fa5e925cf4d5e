// No command the encoder sends equals a special frame (FF x7 FC enter, FD exit, FE zero: the
// drive compares bytes, stm32f4xx_it.c), over the whole code space near that pattern; and the
// per-version ranges a configuration must honour (90061ee's kd range is compiled in at 5).

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "support/lab_drives.h"
#include "wire/can_config.h"
#include "wire/mit_motor_codec.h"

namespace rg::hw {
namespace {

TEST(SpecialFrame, NoCommandNearTheTopCornerEncodesToASpecialFrame) {
  const Scenario lab = rg::testing::with_lab_drives(Scenario{});
  const MotorRanges r = default_can_config(lab.hw, 300.0, 0.05).motors[4].ranges;
  // every field within 16 codes of its top (p within 16 of 0xFFFF): 16^5 commands, decoded
  // from their codes and re-encoded, plus the values just past each code
  int guarded = 0, total = 0;
  for (std::uint32_t p = 0xFFF0; p <= 0xFFFF; ++p) {
    for (std::uint32_t v = 0xFF0; v <= 0xFFF; ++v) {
      for (std::uint32_t kp = 0xFF0; kp <= 0xFFF; ++kp) {
        for (std::uint32_t kd = 0xFF0; kd <= 0xFFF; ++kd) {
          for (std::uint32_t t = 0xFF0; t <= 0xFFF; ++t) {
            const MotorCommand c{uint_to_float(p, r.p, 16), uint_to_float(v, r.v, 12),
                                 uint_to_float(kp, r.kp, 12), uint_to_float(kd, r.kd, 12),
                                 uint_to_float(t, r.t, 12)};
            bool g = false;
            const CanFrame f = encode_motor_command(5, c, r, &g);
            std::uint8_t code = 0;
            ASSERT_FALSE(is_special_pattern(f, code))
                << std::hex << p << " " << v << " " << kp << " " << kd << " " << t;
            guarded += g;
            ++total;
          }
        }
      }
    }
  }
  EXPECT_EQ(total, 1 << 20);
  EXPECT_EQ(guarded, 3);  // t = FFC, FFD, FFE with every other field at its top
  // the example: p 12.5, v 65, kp 500, kd 5, t 21.8133 was FF FF FF FF FF FF FF FC
  bool g = false;
  const CanFrame f = encode_motor_command(5, {12.5, 65, 500, 5, 21.8133}, r, &g);
  EXPECT_TRUE(g);
  EXPECT_EQ(f.data[6], 0xEF);
  EXPECT_EQ(f.data[7], 0xFC);
}

TEST(DriveVersionRanges, NinetyOneKdIsFixedAtFiveAndAnotherValueIsRefused) {
  DriveFlash flash{40.0, 0.091, 6.0, 12.0};
  EXPECT_EQ(motor_ranges(DriveFirmware::k90061ee, flash).kd.max, 5.0);
  EXPECT_EQ(motor_ranges(DriveFirmware::k63b3d11, flash).kd.max, 12.0);
  // kd 4.999 over 0..12 arrived at a 90061ee drive as 2.08: now it is sent over 0..5
  const MotorRanges r = motor_ranges(DriveFirmware::k90061ee, flash);
  MotorFrameKind kind;
  MotorCommand got;
  DecodeStats stats;
  MotorRanges drive;  // 90061ee's compiled-in ranges
  drive.kd = {0.0, 5.0};
  ASSERT_EQ(decode_motor_frame(encode_motor_command(1, {0, 0, 0, 4.999, 0}, r), 1, drive, kind, got,
                               stats),
            DecodeResult::kOk);
  EXPECT_NEAR(got.kd, 4.999, 5.0 / 4095);
  Scenario s = rg::testing::with_lab_drives(Scenario{});
  s.hw.drive_firmware = "08bfade,08bfade,90061ee,08bfade,08bfade,08bfade,08bfade";
  try {
    check_can_config(default_can_config(s.hw, 300.0, 0.05));  // j3's KD_MAX is 6 in the lab
    FAIL() << "a 90061ee drive with hw.drive_kd_max 6 must be refused";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("hw.drive_kd_max: drive j3 runs 90061ee", 0), 0u) << what;
    EXPECT_NE(what.find("fix: "), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  s.hw.drive_kd_max[2] = 5.0;
  EXPECT_NO_THROW(check_can_config(default_can_config(s.hw, 300.0, 0.05)));
}

// 90061ee's MOTOR_MODE commutates with torque_control and field_weaken commented out (fsm.c:68-69):
// a run would enable a joint that stays limp. hw-check may still read it; a run may not use it.
TEST(DriveVersionRanges, NinetyOneAppliesNoCommandSoARunRefusesItAndHwCheckDoesNot) {
  EXPECT_FALSE(applies_commands(DriveFirmware::k90061ee));
  EXPECT_TRUE(applies_commands(DriveFirmware::k63b3d11));
  EXPECT_TRUE(applies_commands(DriveFirmware::k08bfade));
  Scenario s = rg::testing::with_lab_drives(Scenario{});
  EXPECT_NO_THROW(check_commandable(default_can_config(s.hw, 300.0, 0.05)));
  s.hw.drive_firmware = "08bfade,08bfade,08bfade,08bfade,90061ee,08bfade,08bfade";
  const CanConfig config = default_can_config(s.hw, 300.0, 0.05);
  EXPECT_NO_THROW(check_can_config(config));  // j5's KD_MAX is 5: hw-check may talk to it
  try {
    check_commandable(config);
    FAIL() << "a run must refuse a 90061ee drive";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("hw.drive_firmware: drive j5 (CAN id 5) runs 90061ee", 0), 0u) << what;
    EXPECT_NE(what.find("fix: flash 63b3d11 or later"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rg::hw
