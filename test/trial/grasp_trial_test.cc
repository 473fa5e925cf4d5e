#include "trial/grasp_trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenario/scenario_loader.h"
#include "support/lab_drives.h"

namespace rg {
namespace {

class GraspTrialTest : public ::testing::Test {
 protected:
  Scenario s_ = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  ModelPtr model_ = build_model(s_);
  GraspTrialRunner runner_{model_.get(), s_};
};

TEST_F(GraspTrialTest, EveryControllerPicksAndPlacesTheCupAtTheNominalLocation) {
  for (ControllerKind kind :
       {ControllerKind::kBaseline, ControllerKind::kPartial, ControllerKind::kFull}) {
    const TrialResult r = runner_.run(kind, {0.0, 0.0}, 1);
    EXPECT_TRUE(r.record.success) << to_string(kind) << ": " << to_string(r.record.outcome);
    EXPECT_EQ(r.status.phase, GraspPhase::kDone);
    EXPECT_GT(r.record.time_to_grasp, 0.0);
    // a firm grasp, not a crushing one: a few newtons per tip (squeeze force 7 N)
    EXPECT_GT(r.record.peak_force, 1.0);
    EXPECT_LT(r.record.peak_force, 20.0);
  }
}

// A cup 25 mm off the palm's axis: the palm ray meets its side behind its widest line, so a
// close aimed at d_palm + r pinched it on a chord ahead of its axis and a 0.3 kg cup pivoted out
// of the pinch on the lift (14 of the 16 cells of these two rows dropped). Aimed at the circle the
// inward rays saw, the pinch holds it. (The geometry of the aim, without the rangefinders' 3 mm
// noise: with it 3 of these 4 hold, one close aimed at a noisy circle misses.)
TEST_F(GraspTrialTest, AnOffAxisHeavyCupIsPinchedAtItsWidestLine) {
  Scenario heavy = s_;
  heavy.object.mass = 0.3;
  heavy.sensors.tof_noise_std = 0.0;
  ModelPtr model = build_model(heavy);
  GraspTrialRunner runner{model.get(), heavy};
  for (double x : {-0.10, -0.15}) {
    for (double y : {-0.025, 0.025}) {
      const TrialResult r = runner.run(ControllerKind::kPartial, {x, y}, 1);
      EXPECT_TRUE(r.record.success) << x << ", " << y << ": " << to_string(r.record.outcome);
      EXPECT_EQ(r.status.trigger, TriggerCause::kNear) << x << ", " << y;
    }
  }
}

// sim.wire_codecs with default drives (KD_MAX 5): j1..j4's kd of 12, 12, 6, 6 cannot travel, so
// the wire saturates those four fields on every controller tick, and the record says so.
TEST_F(GraspTrialTest, TheWireClampsOfATrialAreInItsRecord) {
  Scenario s = rg::testing::with_lab_drives(s_);
  s.sim.wire_codecs = true;
  s.hw.drive_kd_max = {5, 5, 5, 5, 5, 5, 5};
  s.task.time_limit = 1.0;
  ASSERT_GT(s.arm.kd[3], 5.0);
  ASSERT_LE(s.arm.kd[4], 5.0);
  for (bool on : {true, false}) {
    s.sim.wire_codecs = on;
    const GraspTrialRunner runner{model_.get(), s};
    int ticks = 0;
    const TrialResult r =
        runner.run(ControllerKind::kFull, {0.0, 0.0}, 1, [&](const TrialTick&) { ++ticks; });
    const auto& n = r.record.wire_clamps;
    EXPECT_GT(ticks, 250);
    EXPECT_EQ(n[static_cast<int>(hw::ClampKind::kArmGain)], on ? 4 * ticks : 0);
    for (hw::ClampKind k : {hw::ClampKind::kArmTorque, hw::ClampKind::kFingerTorque,
                            hw::ClampKind::kFingerGain, hw::ClampKind::kPositionVelocity}) {
      EXPECT_EQ(n[static_cast<int>(k)], 0) << hw::clamp_kind_name(k);
    }
  }
}

TEST_F(GraspTrialTest, FarFromTheHandNothingIsGrasped) {
  // 10 cm beyond the nominal location: out of the fingers' reach
  const TrialResult r = runner_.run(ControllerKind::kPartial, {0.10, 0.0}, 1);
  EXPECT_FALSE(r.record.success);
  EXPECT_EQ(r.record.outcome, TrialOutcome::kMissed);
}

TEST_F(GraspTrialTest, AMujocoWarningIsRecordedAsASimulationFault) {
  const TrialResult r = runner_.run(ControllerKind::kFull, {0.0, 0.0}, 1, {},
                                    [](SimBackend& b) { b.mutable_data()->qvel[0] = 1e300; });
  EXPECT_EQ(r.record.outcome, TrialOutcome::kSimFault);
  EXPECT_NE(r.record.fault.find("mjWARN_"), std::string::npos) << r.record.fault;
}

// The nominal cell of the grid study as the study runs it (its seed), with the full controller:
// the new columns tell one consistent story.
TEST_F(GraspTrialTest, NominalCellColumnsAreConsistentWithTheSuccessRule) {
  const TrialResult r =
      runner_.run(ControllerKind::kFull, {0.0, 0.0}, trial_seed(s_.seed, ControllerKind::kFull, 0));
  const TrialRecord& rec = r.record;
  ASSERT_TRUE(rec.success) << to_string(rec.outcome);
  EXPECT_NEAR(rec.obj_start_x_mm, s_.task.target_xy[0] * 1e3, 1e-6);
  EXPECT_NEAR(rec.obj_start_y_mm, s_.task.target_xy[1] * 1e3, 1e-6);
  // touched before the grasp was declared, and before the trial ended
  EXPECT_GE(rec.first_contact_time, 0.0);
  EXPECT_LE(rec.first_contact_time, rec.time_to_grasp);
  // the cup ahead of the palm, between the fingers, at the lift
  ASSERT_TRUE(std::isfinite(rec.grasp_dx_mm) && std::isfinite(rec.grasp_dy_mm) &&
              std::isfinite(rec.grasp_dz_mm));
  EXPECT_GT(rec.grasp_dx_mm, 0.0);
  EXPECT_LT(rec.grasp_dx_mm, 200.0);
  EXPECT_LT(std::abs(rec.grasp_dy_mm), 60.0);
  EXPECT_LT(std::abs(rec.grasp_dz_mm), 60.0);
  // in the hand at the release, set down where the release began, standing
  EXPECT_GT(rec.release_contacts, 0);
  EXPECT_LE(rec.set_down_mm, s_.task.set_down_tolerance * 1e3);
  EXPECT_LT(rec.obj_end_tilt_deg, s_.task.upright_tolerance_deg);
  EXPECT_NEAR(rec.place_error_mm,
              std::hypot(rec.obj_end_x_mm - s_.task.place_xy[0] * 1e3,
                         rec.obj_end_y_mm - s_.task.place_xy[1] * 1e3),
              1e-6);
  EXPECT_EQ(rec.ik_unreachable, r.status.ik_unreachable);
  const auto reasons = std::count(rec.regrasp_reasons.begin(), rec.regrasp_reasons.end(), '+');
  EXPECT_EQ(rec.regrasps == 0 ? 0 : reasons + 1, rec.regrasps) << rec.regrasp_reasons;
}

// The paper's success does not ask where on the table the object ends: the baseline carries a cup
// displaced towards it and sideways off-centre, places it as if it sat at the commanded depth, and
// sets it down standing more than 3 cm (the removed task.place_tolerance) from task.place_xy.
// These cells were found in the 25 mm study's trials.csv (place_error_mm 31-33 mm); if the model or
// controller changes so that none of them does this any more, pick others from there.
TEST_F(GraspTrialTest, SetDownOffThePlacePointStillSucceeds) {
  int off_but_successful = 0;
  std::ostringstream seen;
  for (const std::array<double, 2> offset :
       {std::array<double, 2>{-0.050, -0.025}, {-0.075, -0.025}, {-0.075, 0.025}}) {
    const TrialResult r = runner_.run(ControllerKind::kBaseline, offset, 1);
    seen << " " << to_string(r.record.outcome) << " at " << r.record.place_error_mm << " mm";
    if (r.record.success && r.record.place_error_mm > 30.0) ++off_but_successful;
  }
  EXPECT_GT(off_but_successful, 0) << seen.str();
}

// The rule's gates one at a time: the nominal full-controller trial, with the simulation's object
// moved by hand at one moment (observer + on_backend give the backend; the change acts from the
// next step).
class GraspTrialTamperTest : public GraspTrialTest {
 protected:
  TrialResult run_tampered(GraspPhase when, const std::array<double, 3>& move_to_xyz_offset,
                           bool to_start) {
    SimBackend* backend = nullptr;
    bool done = false;
    const auto tamper = [&](const TrialTick& t) {
      if (done || t.status.phase != when) return;
      done = true;
      mjData* d = backend->mutable_data();
      const int body = mj_name2id(model_.get(), mjOBJ_BODY, "object");
      const int joint = model_->body_jntadr[body];
      mjtNum* q = d->qpos + model_->jnt_qposadr[joint];
      if (to_start) {
        q[0] = s_.task.target_xy[0];
        q[1] = s_.task.target_xy[1];
        q[2] = start_z_;
      }
      for (int i = 0; i < 3; ++i) q[i] += move_to_xyz_offset[i];
      q[3] = 1;  // standing
      q[4] = q[5] = q[6] = 0;
      mju_zero(d->qvel + model_->jnt_dofadr[joint], 6);
    };
    const TrialResult r =
        runner_.run(ControllerKind::kFull, {0.0, 0.0}, 1, tamper, [&](SimBackend& b) {
          backend = &b;
          start_z_ = b.body_pose("object").pos[2];
        });
    EXPECT_TRUE(done) << "never reached " << to_string(when);
    return r;
  }
  double start_z_ = 0.0;
};

TEST_F(GraspTrialTamperTest, TakenOutOfTheHandBeforeTheReleaseIsDropped) {
  // during transport the cup is put back where it stood: standing, resting, but not carried
  const TrialResult r = run_tampered(GraspPhase::kTransport, {0.0, 0.0, 0.0}, true);
  EXPECT_EQ(r.status.phase, GraspPhase::kDone);
  EXPECT_EQ(r.record.release_contacts, 0);
  EXPECT_LT(r.record.obj_end_tilt_deg, s_.task.upright_tolerance_deg);
  EXPECT_FALSE(r.record.success);
  EXPECT_EQ(r.record.outcome, TrialOutcome::kDropped);
}

// The success is judged at the place (carried there in the hand); what happens after the release
// is the set-down's judgement.
TEST_F(GraspTrialTamperTest, MovedAwayAfterTheReleaseIsASuccessNotSetDown) {
  // once the hand has withdrawn the cup is shifted 8 cm along +x (away from the hand): it stands
  // and rests, 8 cm from where it was released
  const TrialResult r = run_tampered(GraspPhase::kDone, {0.08, 0.0, 0.0}, false);
  EXPECT_GT(r.record.release_contacts, 0);
  EXPECT_GT(r.record.set_down_mm, s_.task.set_down_tolerance * 1e3);
  EXPECT_LT(r.record.obj_end_tilt_deg, s_.task.upright_tolerance_deg);
  EXPECT_TRUE(r.record.success);
  EXPECT_EQ(r.record.set_down, 0);
}

TEST_F(GraspTrialTamperTest, LeftAloneAfterTheReleaseIsSetDown) {
  const TrialResult r = run_tampered(GraspPhase::kDone, {0.0, 0.0, 0.0}, false);
  EXPECT_TRUE(r.record.success);
  EXPECT_EQ(r.record.set_down, 1);
}

TEST_F(GraspTrialTamperTest, KnockedOffTheTableAfterTheReleaseIsNotSetDown) {
  // pushed over the table's edge (y = -0.5 m) onto the floor
  const TrialResult r = run_tampered(GraspPhase::kDone, {0.0, -0.30, 0.0}, false);
  EXPECT_TRUE(r.record.success);
  EXPECT_EQ(r.record.set_down, 0);
  EXPECT_LT(r.record.obj_end_z_mm, s_.scene.surface_z * 1e3);
}

TEST(TrialSeed, DependsOnSeedControllerAndCellOnly) {
  EXPECT_EQ(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kFull, 7));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kFull, 8));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kPartial, 7));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(2, ControllerKind::kFull, 7));
}

}  // namespace
}  // namespace rg
