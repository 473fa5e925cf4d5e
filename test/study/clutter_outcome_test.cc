#include "study/clutter_outcome.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

// An attempt that put its target in the bin.
ClutterEvidence success() {
  ClutterEvidence e;
  e.in_bin = e.grasped = e.finished = true;
  return e;
}

TEST(ClassifyAttempt, TheTargetInTheBinIsASuccess) {
  EXPECT_EQ(classify_attempt(success()), ClutterOutcome::kSuccess);
  // the bin decides, not the controller: an object knocked into it counts as well
  ClutterEvidence pushed;
  pushed.in_bin = true;
  EXPECT_EQ(classify_attempt(pushed), ClutterOutcome::kSuccess);
}

TEST(ClassifyAttempt, AFaultOutranksEverything) {
  ClutterEvidence e = success();
  e.sim_fault = true;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kSimFault);
  e.false_positive = true;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kSimFault);
}

TEST(ClassifyAttempt, ADetectionOfNothingIsAFalsePositive) {
  ClutterEvidence e;
  e.false_positive = true;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kFalsePositive);
  e.grasped = e.finished = true;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kFalsePositive);
}

TEST(ClassifyAttempt, GraspedButNotInTheBinIsDropped) {
  ClutterEvidence e = success();
  e.in_bin = false;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kDropped);
  e.finished = false;  // lost on the way when the time ran out: still dropped
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kDropped);
}

TEST(ClassifyAttempt, NeverGraspedAndUnfinishedIsATimeout) {
  ClutterEvidence e;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kTimeout);
}

TEST(ClassifyAttempt, NeverGraspedAndFinishedIsMissed) {
  ClutterEvidence e;
  e.finished = true;
  EXPECT_EQ(classify_attempt(e), ClutterOutcome::kMissed);
}

TEST(ClassifyAttempt, EveryOutcomeHasItsName) {
  EXPECT_STREQ(to_string(ClutterOutcome::kSuccess), "success");
  EXPECT_STREQ(to_string(ClutterOutcome::kDropped), "dropped");
  EXPECT_STREQ(to_string(ClutterOutcome::kMissed), "missed");
  EXPECT_STREQ(to_string(ClutterOutcome::kFalsePositive), "false_positive");
  EXPECT_STREQ(to_string(ClutterOutcome::kTimeout), "timeout");
  EXPECT_STREQ(to_string(ClutterOutcome::kSimFault), "sim_fault");
}

}  // namespace
}  // namespace rg
