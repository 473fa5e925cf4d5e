#include "experiment/trial_classification.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

// A trial that did everything right.
TrialEvidence success() {
  TrialEvidence e;
  e.lifted = e.done = e.finished = e.grasped = true;
  e.in_hand_at_release = e.resting = e.upright = e.set_down = true;
  return e;
}

TEST(ClassifyTrial, EverythingRightIsASuccess) {
  EXPECT_EQ(classify_trial(success()), TrialOutcome::kSuccess);
}

TEST(ClassifyTrial, AFaultOutranksEverything) {
  TrialEvidence e = success();
  e.sim_fault = true;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kSimFault);
  e.fell_before_lift = true;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kSimFault);
}

TEST(ClassifyTrial, FallingBeforeTheLiftIsKnockedOver) {
  TrialEvidence e;
  e.fell_before_lift = true;
  e.grasped = true;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kKnockedOver);
}

TEST(ClassifyTrial, CarriedOrHeldButNotSetDownIsDropped) {
  for (bool TrialEvidence::*missing :
       {&TrialEvidence::done, &TrialEvidence::in_hand_at_release, &TrialEvidence::resting,
        &TrialEvidence::upright, &TrialEvidence::set_down}) {
    TrialEvidence e = success();
    e.*missing = false;
    EXPECT_EQ(classify_trial(e), TrialOutcome::kDropped);
  }
  TrialEvidence held;  // held and lifting when it slipped out, never carried
  held.grasped = true;
  EXPECT_EQ(classify_trial(held), TrialOutcome::kDropped);
}

TEST(ClassifyTrial, NeverHeldIsTimeoutMissedOrKnockedOver) {
  TrialEvidence e;
  e.upright = true;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kTimeout);
  e.finished = true;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kMissed);
  e.upright = false;
  EXPECT_EQ(classify_trial(e), TrialOutcome::kKnockedOver);
}

}  // namespace
}  // namespace rg
