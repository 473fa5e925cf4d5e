#include "trial/start_clearance.h"

#include <gtest/gtest.h>

#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

constexpr ControllerKind kEveryKind[] = {ControllerKind::kBaseline, ControllerKind::kPartial,
                                         ControllerKind::kFull};

class StartClearanceTest : public ::testing::Test {
 protected:
  Scenario s_ = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  ModelPtr model_ = build_model(s_);
  GraspTrialRunner runner_{model_.get(), s_};
  StartClearance clearance_{model_.get(), s_, runner_.start_q()};

  // [s] when a robot geom first touches the cup in the trial of this cell (-1: not before t_end)
  double first_robot_contact(ControllerKind kind, double dx, double dy, double t_end) {
    Scenario s = s_;
    s.task.time_limit = t_end;
    GraspTrialRunner runner(model_.get(), s);
    double first = -1.0;
    runner.run(kind, {dx, dy}, 1, [&](const TrialTick& t) {
      if (first < 0 && t.backend.robot_object_contacts() > 0) first = t.state.time;
    });
    return first;
  }
};

// The default study starts at the pre-grasp: the nominal cell and the cells ahead of the open hand
// are trials; a cup behind the palm, in the corridor the hand came in on, or between the open
// fingers is not.
TEST_F(StartClearanceTest, TheNominalCellIsATrialAndACupBehindTheHandIsNot) {
  ASSERT_TRUE(s_.task.start_at_pregrasp);
  const double back = -(s_.task.grasp_depth + s_.task.approach_distance);  // the palm, from target
  for (ControllerKind kind : kEveryKind) {
    EXPECT_FALSE(clearance_.inside_hand(kind, {0.0, 0.0})) << to_string(kind);
    EXPECT_FALSE(clearance_.inside_hand(kind, {0.10, 0.10})) << to_string(kind);
    // beside the hand, well clear of the open tips: the hand passes it
    EXPECT_FALSE(clearance_.inside_hand(kind, {back + 0.05, 0.25})) << to_string(kind);
    // between the open fingers, and under the forearm behind the palm
    EXPECT_TRUE(clearance_.inside_hand(kind, {back + 0.08, 0.0})) << to_string(kind);
    EXPECT_TRUE(clearance_.inside_hand(kind, {back - 0.10, 0.0})) << to_string(kind);
  }
}

// The check against the trials themselves (the evidence: trials touched before 0.6 s):
// every trial whose cup a robot geom touches in its first 0.6 s (the hand has moved 5 cm of its 25
// cm approach) is a cell the check calls inside the hand; and some of those cells are, so the
// comparison is not empty.
TEST_F(StartClearanceTest, EveryTrialThatTouchesTheCupAtOnceIsACellInsideTheHand) {
  const double step = 0.025;  // the CI grid's cells
  for (ControllerKind kind : {ControllerKind::kBaseline, ControllerKind::kFull}) {
    int touched_early = 0;
    for (double dy : {0.0, 0.05}) {
      for (double dx = -0.30; dx <= 0.0; dx += step) {
        const double touched = first_robot_contact(kind, dx, dy, 0.6);
        if (touched < 0) continue;
        ++touched_early;
        EXPECT_TRUE(clearance_.inside_hand(kind, {dx, dy}))
            << to_string(kind) << " (" << dx << ", " << dy << ") touched at " << touched;
      }
    }
    EXPECT_GT(touched_early, 3) << to_string(kind);
  }
}

}  // namespace
}  // namespace rg
