#include "experiment/grasp_trial.h"

#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"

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
    // a firm grasp, not a crushing one: a few newtons per tip (squeeze force 4 N)
    EXPECT_GT(r.record.peak_force, 1.0);
    EXPECT_LT(r.record.peak_force, 20.0);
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

TEST(TrialSeed, DependsOnSeedControllerAndCellOnly) {
  EXPECT_EQ(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kFull, 7));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kFull, 8));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(1, ControllerKind::kPartial, 7));
  EXPECT_NE(trial_seed(1, ControllerKind::kFull, 7), trial_seed(2, ControllerKind::kFull, 7));
}

}  // namespace
}  // namespace rg
