#include "control/grasp_trigger.h"

#include <gtest/gtest.h>

namespace rg {
namespace {

SensorFrame clear() {
  SensorFrame s;
  s.proximity.fill(0.2);
  return s;
}

constexpr double kOpen = 1.6;  // fingertip angles of a hand that has not wrapped [rad]

TEST(GraspTrigger, NothingNearbyTriggersNothing) {
  EXPECT_EQ(trigger_cause(trigger_conditions(clear(), {kOpen, kOpen}, ReflexParams{})),
            TriggerCause::kNone);
}

TEST(GraspTrigger, PalmCloseTriggersNear) {
  SensorFrame s = clear();
  s.proximity[kPalm] = 0.049;
  const TriggerConditions c = trigger_conditions(s, {kOpen, kOpen}, ReflexParams{});
  EXPECT_TRUE(c.near && c.far);
  EXPECT_EQ(trigger_cause(c), TriggerCause::kNear);
}

TEST(GraspTrigger, WrappedTipsNeedTheObjectBetweenTheFingers) {
  const ReflexParams p;
  SensorFrame s = clear();
  const double wrapped = p.theta_close - 0.01;
  EXPECT_EQ(trigger_cause(trigger_conditions(s, {wrapped, wrapped}, p)), TriggerCause::kNone);
  s.proximity[kPalm] = 0.08;  // beta_far
  EXPECT_EQ(trigger_cause(trigger_conditions(s, {wrapped, wrapped}, p)), TriggerCause::kTips);
  // one finger wrapped is not enough
  EXPECT_EQ(trigger_cause(trigger_conditions(s, {wrapped, kOpen}, p)), TriggerCause::kNone);
}

TEST(GraspTrigger, EitherForwardRayBlockedTriggersOcclude) {
  SensorFrame s = clear();
  s.proximity[kFwdR] = 0.039;
  EXPECT_EQ(trigger_cause(trigger_conditions(s, {kOpen, kOpen}, ReflexParams{})),
            TriggerCause::kOcclude);
  s.proximity[kFwdR] = 0.041;
  EXPECT_EQ(trigger_cause(trigger_conditions(s, {kOpen, kOpen}, ReflexParams{})),
            TriggerCause::kNone);
}

}  // namespace
}  // namespace rg
