#include "sim/tof_sensor.h"

#include <gtest/gtest.h>

#include "control/arm_ik.h"
#include "sim/sim_backend.h"

namespace rg {
namespace {

// The hand held level with its palm at (0.45, 0, 0.85); a thin plate stands `gap` ahead of it.
SensorFrame sense_with_plate_ahead(double gap) {
  Scenario s;
  const double face = 0.45 + gap;
  const std::string plate =
      "<geom type=\"box\" contype=\"0\" conaffinity=\"0\" size=\"0.005 0.02 "
      "0.02\" pos=\"" +
      std::to_string(face + 0.005) + " 0 0.85\"/>\n";
  ModelPtr m = build_model(s.model.scene, {}, s.model.timestep, gap > 0 ? plate : "");
  SimBackend backend(m.get(), s, 1);
  const ArmIkResult ik = solve_arm_ik_horizontal(PlatformGeometry{}.arm, {0.45, 0, 0.85}, 0.0);
  EXPECT_TRUE(ik.success);
  std::array<double, kArmJoints> q{};
  for (int i = 0; i < kArmJoints; ++i) q[i] = ik.q[i];
  backend.reset(q, {});
  RobotState state;
  SensorFrame sensors;
  backend.read(state, sensors);
  return sensors;
}

TEST(TofSensor, PalmRayReadsTheDistanceToAPlateWithinOneMillimetre) {
  for (double gap : {0.030, 0.080, 0.150}) {
    EXPECT_NEAR(sense_with_plate_ahead(gap).proximity[kPalm], gap, 0.001) << gap;
  }
}

TEST(TofSensor, AMissReadsMaxRange) {
  const SensorFrame f = sense_with_plate_ahead(0.0);  // no plate
  const double max_range = SensorConfig{}.tof_max_range;
  for (int ch : {kOutL, kFwdL, kPalm, kFwdR, kOutR}) EXPECT_EQ(f.proximity[ch], max_range) << ch;
  // the inward rays see the other fingertip across the open hand: 113 mm - 2 radii
  EXPECT_NEAR(f.proximity[kInL], 0.093, 0.001);
  EXPECT_NEAR(f.proximity[kInR], 0.093, 0.001);
}

TEST(TofSensor, HitBeyondMaxRangeReadsMaxRange) {
  EXPECT_EQ(sense_with_plate_ahead(0.25).proximity[kPalm], SensorConfig{}.tof_max_range);
}

}  // namespace
}  // namespace rg
