#include "sim/tof_sensor.h"

#include <gtest/gtest.h>

#include "control/arm_ik.h"
#include "sim/sim_backend.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

// The hand held level with its palm at (0.45, 0, 0.85); a thin plate stands `gap` ahead of the
// palm ToF, which sits on the palm block 21 mm ahead of the palm origin (the finger bases' line).
SensorFrame sense_with_plate_ahead(double gap) {
  Scenario s;
  const double face = 0.45 + PlatformGeometry{}.palm.tof_x + gap;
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

// What measure_tof computed before it skipped out-of-reach geoms: mj_ray over every geom.
std::array<double, kNumProximity> tof_by_mj_ray(const mjModel* m, const mjData* d,
                                                const PlatformMap& map, double max_range) {
  std::array<double, kNumProximity> out{};
  for (int i = 0; i < kNumProximity; ++i) {
    const int site = map.tof_site[i];
    const mjtNum* mat = d->site_xmat + 9 * site;
    const mjtNum dir[3] = {mat[2], mat[5], mat[8]};
    int geom = -1;
    const mjtNum hit =
        mj_ray(m, d, d->site_xpos + 3 * site, dir, nullptr, 1, m->site_bodyid[site], &geom);
    out[i] = (hit < 0 || hit > max_range) ? max_range : hit;
  }
  return out;
}

TEST(TofSensor, ReadsBitwiseWhatMjRayReadsThroughWholeTrials) {
  Scenario s;
  const ModelPtr m = build_model(s);
  const GraspTrialRunner runner(m.get(), s);
  int compared = 0, hits = 0;
  // grasps, re-grasps and a knocked-over cup: the fingers, the cup and the table in every pose
  for (const std::array<double, 2> offset :
       {std::array<double, 2>{0.0, 0.0}, {0.03, 0.02}, {-0.1, 0.0}, {0.05, -0.05}}) {
    runner.run(ControllerKind::kFull, offset, 1, [&](const TrialTick& t) {
      const mjData* d = t.backend.data();
      for (double range : {0.2, 1.5}) {  // 1.5 m: the table and floor are in range too
        std::array<double, kNumProximity> fast{};
        measure_tof(m.get(), d, t.backend.map(), range, fast);
        const auto reference = tof_by_mj_ray(m.get(), d, t.backend.map(), range);
        for (int i = 0; i < kNumProximity; ++i) {
          ASSERT_EQ(fast[i], reference[i]) << "channel " << i << " at t=" << t.state.time;
          hits += fast[i] < range;
        }
        ++compared;
      }
    });
  }
  EXPECT_GT(compared, 4000);
  EXPECT_GT(hits, compared);  // most frames see something: the comparison is not of misses
}

}  // namespace
}  // namespace rg
