#include "trial/trial_classification.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

// A trial that did everything right.
TrialEvidence success() {
  TrialEvidence e;
  e.lifted = e.done = e.finished = e.grasped = e.released = true;
  e.in_hand_at_release = e.resting = e.upright = e.set_down = true;
  return e;
}

TEST(ClassifyTrial, EverythingRightIsASuccess) {
  EXPECT_EQ(classify_trial(success()), TrialOutcome::kSuccess);
  EXPECT_TRUE(set_down_after(success()));
}

// The paper's success is judged at the place, before the release: how the object was then set
// down is the set-down judgement, not the outcome.
TEST(ClassifyTrial, CarriedToThePlaceIsASuccessHoweverItIsSetDown) {
  for (bool TrialEvidence::*missing : {&TrialEvidence::done, &TrialEvidence::resting,
                                       &TrialEvidence::upright, &TrialEvidence::set_down}) {
    TrialEvidence e = success();
    e.*missing = false;
    EXPECT_EQ(classify_trial(e), TrialOutcome::kSuccess);
    EXPECT_FALSE(set_down_after(e));
  }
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

TEST(ClassifyTrial, CarriedOrHeldButLostBeforeThePlaceIsDropped) {
  for (bool TrialEvidence::*missing :
       {&TrialEvidence::in_hand_at_release, &TrialEvidence::released}) {
    TrialEvidence e = success();
    e.*missing = false;
    EXPECT_EQ(classify_trial(e), TrialOutcome::kDropped);
    EXPECT_FALSE(set_down_after(e));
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
