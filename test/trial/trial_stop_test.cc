// The early-stop rule of a grasp trial: each stop only where no later event could change the
// outcome the record would get.

#include "trial/trial_stop.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

TrialProgress finished_at_rest() {
  TrialProgress p;
  p.time = 5.0;
  p.lifted = true;
  p.finished_at = 4.9;
  p.rest_since = 4.8;
  return p;
}

TEST(TrialStop, RunsWhileTheControllerWorksAndTheObjectStands) {
  TrialProgress p;
  p.time = 2.0;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
  p.rest_since = 0.0;  // at rest from the start, but the controller has not finished
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
}

TEST(TrialStop, AFallBeforeTheLiftStopsButATiltAfterItDoesNot) {
  TrialProgress p;
  p.tilted_over = true;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kFellBeforeLift);
  p.lifted = true;  // a carried object on its side is judged at the end (dropped or not set down)
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
}

TEST(TrialStop, SettledNeedsTheWholeRestWindowAndNoRobotContact) {
  TrialProgress p = finished_at_rest();
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kSettled);
  p.rest_since = p.time - kRestWindow * 0.5;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
  p = finished_at_rest();
  p.robot_touches = true;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
  p.rest_since = -1.0;
  p.robot_touches = false;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
}

TEST(TrialStop, AMovingObjectIsGivenTheSettleTimeAndNoMore) {
  TrialProgress p = finished_at_rest();
  p.rest_since = -1.0;
  p.time = p.finished_at + kSettleTime - 1e-3;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kRunning);
  p.time = p.finished_at + kSettleTime;
  EXPECT_EQ(decide_trial_stop(p), TrialStop::kSettleTimeout);
}

}  // namespace
}  // namespace rg
