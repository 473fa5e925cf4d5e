#include "control/grasp_evaluator.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

SensorFrame holding() {
  SensorFrame s;
  s.proximity.fill(0.2);
  s.proximity[kPalm] = 0.07;
  s.tip_valid = {true, true};
  s.tip[0].force = {0, 0, 2.0};
  s.tip[1].force = {0, 0, 2.0};
  return s;
}

TEST(GraspEvaluator, EquationTenNeedsEveryCondition) {
  const ReflexParams p;
  EXPECT_TRUE(evaluate_grasp(holding(), {0.0, 0.0}, p).success());
  EXPECT_FALSE(evaluate_grasp(holding(), {0.25, 0.0}, p).success());  // a tip still moving
  SensorFrame s = holding();
  s.tip[1].force[2] = 0.4;  // below gamma_F
  EXPECT_FALSE(evaluate_grasp(s, {0.0, 0.0}, p).success());
  s = holding();
  s.proximity[kPalm] = 0.095;  // the palm does not see the object
  EXPECT_FALSE(evaluate_grasp(s, {0.0, 0.0}, p).success());
  s = holding();
  s.tip_valid[0] = false;  // a dead sensor never confirms a grasp
  EXPECT_FALSE(evaluate_grasp(s, {0.0, 0.0}, p).success());
}

TEST(GraspEvaluator, NormalForceIsTakenByMagnitude) {
  SensorFrame s = holding();
  s.tip[0].force[2] = -1.0;
  EXPECT_TRUE(evaluate_grasp(s, {0.0, 0.0}, ReflexParams{}).forces_ok);
}

}  // namespace
}  // namespace rg
