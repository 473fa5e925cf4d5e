#include "control/grasp_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "control/arm_ik.h"
#include "control/arm_kinematics.h"
#include "control/finger_kinematics.h"
#include "control/grasp_controller_config.h"
#include "core/error.h"
#include "support/allocation_counter.h"

namespace rg {
namespace {

RobotState at_home() {
  RobotState s;
  const ArmIkResult ik = solve_arm_ik_horizontal(PlatformGeometry{}.arm, {0.30, 0.0, 0.85}, 0.0);
  for (int i = 0; i < kArmJoints; ++i) s.arm_q[i] = ik.q[i];
  return s;
}

SensorFrame empty_frame() {
  SensorFrame f;
  f.proximity.fill(0.2);
  f.proximity_valid.fill(true);
  f.tip_valid = {true, true};
  return f;
}

Goal nominal_goal() {
  Goal g;
  g.target = {0.55, 0.0, 0.755};
  g.place = {0.45, -0.25, 0.755};
  g.id = 1;
  return g;
}

// where the open hand's tips are, about, in the gripper frame [m]
constexpr double kOpenTipX = 0.12, kOpenTipY = 0.09;

GraspControllerConfig config_of(ControllerKind kind) {
  GraspControllerConfig c;
  c.kind = kind;
  c.reflexes = reflexes_of(kind);
  c.arm.kp.fill(100);
  c.arm.kd.fill(5);
  return c;
}

// A controller of `kind` that has run its first tick from home with nothing sensed; `at(t)`
// runs the tick at time t with the frame `f` as the test has set it.
struct StartedController {
  explicit StartedController(ControllerKind kind)
      : cfg(config_of(kind)), c(PlatformGeometry{}, cfg), s(at_home()), f(empty_frame()) {
    c.update(s, f, nominal_goal());
  }
  void at(double t) {
    s.time = t;
    c.update(s, f, nominal_goal());
  }
  const GraspStatus& status() const { return c.status(); }
  GraspControllerConfig cfg;
  GraspController c;
  RobotState s;
  SensorFrame f;
};

TEST(ControllerKind, ParsesEveryNameItPrints) {
  for (ControllerKind kind :
       {ControllerKind::kBaseline, ControllerKind::kPartial, ControllerKind::kFull}) {
    EXPECT_EQ(controller_kind(to_string(kind)), kind);
  }
  EXPECT_THROW(controller_kind("reflex"), ConfigError);
}

TEST(GraspController, UpdateNeverAllocates) {
  for (ControllerKind kind :
       {ControllerKind::kBaseline, ControllerKind::kPartial, ControllerKind::kFull}) {
    GraspController c(PlatformGeometry{}, config_of(kind));
    RobotState s = at_home();
    SensorFrame f = empty_frame();
    c.update(s, f, nominal_goal());  // the first call plans the approach
    const test::CountAllocations allocations;
    for (int i = 0; i < 3000; ++i) {
      s.time = i / 300.0;
      // something near the hand now and then, so fields, triggers and re-grasps all run
      f.proximity[kInL] = (i % 200 < 100) ? 0.05 : 0.2;
      f.proximity[kPalm] = (i > 1500) ? 0.04 : 0.2;
      f.tip[0].in_contact = f.tip[1].in_contact = i > 1600;
      f.tip[0].force = {0, 0, i > 1600 ? 1.0 : 0.0};
      c.update(s, f, nominal_goal());
    }
    EXPECT_EQ(allocations.count(), 0) << to_string(kind);
  }
}

TEST(GraspController, BaselineIgnoresTheSensors) {
  GraspController a(PlatformGeometry{}, config_of(ControllerKind::kBaseline));
  GraspController b(PlatformGeometry{}, config_of(ControllerKind::kBaseline));
  RobotState s = at_home();
  SensorFrame quiet = empty_frame(), busy = empty_frame();
  busy.proximity = {0.01, 0.02, 0.03, 0.01, 0.03, 0.02, 0.01};
  busy.tip[0] = {{1, 2, 3}, 0.3, 0.1, true};
  for (int i = 0; i < 1200; ++i) {
    s.time = i / 300.0;
    const JointCommand ca = a.update(s, quiet, nominal_goal());
    const JointCommand cb = b.update(s, busy, nominal_goal());
    for (int j = 0; j < kFingerJoints; ++j) {
      ASSERT_EQ(ca.finger[j].q_des, cb.finger[j].q_des);
      ASSERT_EQ(ca.finger[j].tau_ff, cb.finger[j].tau_ff);
    }
    ASSERT_EQ(a.status().phase, b.status().phase);
  }
}

TEST(GraspController, FieldsBendTheReflexFingersAwayFromAnObstacle) {
  GraspController c(PlatformGeometry{}, config_of(ControllerKind::kPartial));
  RobotState s = at_home();
  SensorFrame f = empty_frame();
  const JointCommand free = c.update(s, f, nominal_goal());
  EXPECT_FALSE(c.status().field_active[kLeft][0]);
  f.proximity[kOutL] = 0.03;  // an obstacle outside the left finger
  const JointCommand pushed = c.update(s, f, nominal_goal());
  EXPECT_TRUE(c.status().field_active[kLeft][0]);
  // the field closes the left finger (positive flexion torque on MCP), right finger untouched
  EXPECT_GT(pushed.finger[kMcp].tau_ff, free.finger[kMcp].tau_ff);
  EXPECT_EQ(pushed.finger[4 + kMcp].tau_ff, free.finger[4 + kMcp].tau_ff);
  EXPECT_LT(pushed.finger[kMcp].kp, free.finger[kMcp].kp);  // compliant while the field acts
}

// one tick of approach, then the palm ray at 45 mm (inside d_near) and the inward rays at d_in
GraspStatus after_palm_trigger(ControllerKind kind, double d_in) {
  GraspController c(PlatformGeometry{}, config_of(kind));
  RobotState s = at_home();
  SensorFrame f = empty_frame();
  c.update(s, f, nominal_goal());
  s.time = 0.5;
  f.proximity[kPalm] = 0.045;
  f.proximity[kInL] = f.proximity[kInR] = d_in;
  c.update(s, f, nominal_goal());
  return c.status();
}

TEST(GraspController, PalmProximityTriggersTheGraspEarly) {
  // contour following aims the close first; the baseline, without the trigger, approaches on
  const GraspStatus status = after_palm_trigger(ControllerKind::kFull, 0.2);
  EXPECT_EQ(status.phase, GraspPhase::kAim);
  EXPECT_EQ(status.trigger, TriggerCause::kNear);
  EXPECT_EQ(after_palm_trigger(ControllerKind::kBaseline, 0.2).phase, GraspPhase::kApproach);
}

TEST(GraspController, TheAimEndsInTheClosingAfterTheMoveTime) {
  StartedController h(ControllerKind::kFull);
  h.f.proximity[kPalm] = 0.045;
  h.at(0.5);
  ASSERT_EQ(h.status().phase, GraspPhase::kAim);
  EXPECT_STREQ(to_string(GraspPhase::kAim), "aim");
  h.at(0.5 + 0.5 * h.cfg.grasp.regrasp_move_time);
  EXPECT_EQ(h.status().phase, GraspPhase::kAim);
  h.at(0.5 + h.cfg.grasp.regrasp_move_time + 1e-6);
  EXPECT_EQ(h.status().phase, GraspPhase::kClosing);
  EXPECT_EQ(h.status().trigger, TriggerCause::kNear);  // the aim's trigger is the close's
}

TEST(GraspController, AnAimAtAnObjectTheInwardRaysNeverSawIsCounted) {
  // the palm ray triggers; with nothing seen between the tips the aim assumes the object on the
  // palm's axis with the default radius, and says so
  const GraspStatus unseen = after_palm_trigger(ControllerKind::kFull, 0.2);
  ASSERT_EQ(unseen.phase, GraspPhase::kAim);
  EXPECT_EQ(unseen.aim_assumed, 1);
  const GraspStatus seen = after_palm_trigger(ControllerKind::kFull, 0.02);
  ASSERT_EQ(seen.phase, GraspPhase::kAim);
  EXPECT_EQ(seen.aim_assumed, 0);
  // the baseline does not aim: nothing to assume
  EXPECT_EQ(after_palm_trigger(ControllerKind::kBaseline, 0.2).aim_assumed, 0);
}

TEST(GraspController, AnAimAtACircleThatHadToBeLimitedIsCounted) {
  // a circle the rays saw as it is: nothing limited
  EXPECT_EQ(after_palm_trigger(ControllerKind::kFull, 0.02).aim_circle_limited, 0);
  // the inward rays' points past each other (each ray reads the tip's whole offset from the
  // axis): the circle's radius comes out below 1 cm and is clamped, which the aim counts
  const double d_in = config_of(ControllerKind::kFull).nominal_tip.y;
  const GraspStatus crossed = after_palm_trigger(ControllerKind::kFull, d_in);
  ASSERT_EQ(crossed.phase, GraspPhase::kAim);
  EXPECT_EQ(crossed.aim_assumed, 0);
  EXPECT_EQ(crossed.aim_circle_limited, 1);
}

TEST(GraspController, TheAimUsesTheWidestPairTheInwardRaysSawNotTheLast) {
  // the tips pass the object: first its diameter between them, then, past its widest line, a
  // chord so short that its circle would be clamped; the aim takes the diameter
  StartedController h(ControllerKind::kFull);
  h.f.proximity[kInL] = h.f.proximity[kInR] = 0.02;  // the diameter
  h.at(0.5);
  h.f.proximity[kInL] = h.f.proximity[kInR] = h.cfg.nominal_tip.y;  // a chord under 1 cm
  h.at(0.55);
  h.f.proximity[kInL] = h.f.proximity[kInR] = 0.2;  // the tips beyond the object
  h.f.proximity[kPalm] = 0.045;
  h.at(0.6);
  ASSERT_EQ(h.status().phase, GraspPhase::kAim);
  EXPECT_EQ(h.status().aim_assumed, 0);
  EXPECT_EQ(h.status().aim_circle_limited, 0) << "the aim took the last, clamped chord";
}

TEST(GraspController, ReachingTheTargetUntriggeredStartsTheFallbackGrasp) {
  GraspController c(PlatformGeometry{}, config_of(ControllerKind::kPartial));
  RobotState s = at_home();
  const SensorFrame f = empty_frame();
  for (int i = 0; i < 3000 && c.status().phase == GraspPhase::kApproach; ++i) {
    s.time = i / 300.0;
    c.update(s, f, nominal_goal());
  }
  EXPECT_EQ(c.status().phase, GraspPhase::kClosing);
  EXPECT_EQ(c.status().trigger, TriggerCause::kTarget);
}

TEST(GraspController, AnUnreachableFingerTargetIsCountedNeverClamped) {
  GraspControllerConfig cfg = config_of(ControllerKind::kFull);
  cfg.nominal_tip = {0.20, 0.08, 0.0};  // 20 cm ahead of the palm: beyond either finger
  GraspController c(PlatformGeometry{}, cfg);
  RobotState s = at_home();
  const JointCommand cmd = c.update(s, empty_frame(), nominal_goal());
  EXPECT_EQ(c.status().ik_unreachable, 2);  // both fingers
  const FingerGeometry g;
  for (int i = 0; i < kFingerJoints; ++i) {
    EXPECT_GE(cmd.finger[i].q_des, g.q_min[i % kFingerJointsPerFinger]) << i;
    EXPECT_LE(cmd.finger[i].q_des, g.q_max[i % kFingerJointsPerFinger]) << i;
  }
  EXPECT_EQ(c.command_corrections(), 0) << "the controller itself kept the command in range";
  // a new goal restarts the count from the nominal pose's own
  Goal again = nominal_goal();
  again.id = 2;
  c.update(s, empty_frame(), again);
  EXPECT_EQ(c.status().ik_unreachable, 2);
}

// Runs c on an empty frame until it reaches the target and closes, then for the closing
// flexion's time: the commands at the start of the close and at its end.
struct CloseAtTarget {
  JointCommand open, closed;
  TriggerCause trigger = TriggerCause::kNone;
};
CloseAtTarget close_at_target(GraspController& c, const GraspControllerConfig& cfg) {
  CloseAtTarget r;
  RobotState s = at_home();
  const SensorFrame f = empty_frame();
  int i = 0;
  for (; i < 6000 && c.status().phase == GraspPhase::kApproach; ++i) {
    s.time = i / 300.0;
    r.open = c.update(s, f, nominal_goal());
  }
  r.trigger = c.status().trigger;
  r.closed = r.open;
  for (int k = 0; k < 300 * cfg.grasp.flex_close_time + 3; ++k, ++i) {
    s.time = i / 300.0;
    r.closed = c.update(s, f, nominal_goal());
  }
  return r;
}

TEST(GraspController, WithNothingSensedEveryControllerClosesByFlexion) {
  // the baseline always (the paper's "simple closing maneuver"); the reflex controllers when no
  // sensor places the object at the target (beside the palm ray, behind the tips), where a
  // squeeze on the tips' line would close in front of it
  for (ControllerKind kind :
       {ControllerKind::kBaseline, ControllerKind::kPartial, ControllerKind::kFull}) {
    const GraspControllerConfig cfg = config_of(kind);
    GraspController c(PlatformGeometry{}, cfg);
    const CloseAtTarget r = close_at_target(c, cfg);
    ASSERT_EQ(r.trigger, TriggerCause::kTarget) << to_string(kind);
    for (int fi = 0; fi < 2; ++fi) {
      for (int j : {1, 2, 3}) {
        const int k = fi * kFingerJointsPerFinger + j;
        // s.finger_q stays at zero here, so the closed pose is zero + flex_close (within limits)
        EXPECT_NEAR(r.closed.finger[k].q_des,
                    std::min(cfg.grasp.flex_close, FingerGeometry{}.q_max[j]), 1e-9)
            << to_string(kind) << " " << k;
        EXPECT_GE(r.closed.finger[k].q_des, r.open.finger[k].q_des - 1e-12) << k;
        EXPECT_EQ(r.closed.finger[k].tau_ff, 0.0) << "no force control in this close";
      }
    }
    // the reflex controllers still evaluate: eq. (10) cannot hold on an empty frame, no lift
    if (kind != ControllerKind::kBaseline) {
      EXPECT_EQ(c.status().phase, GraspPhase::kClosing);
    }
  }
}

TEST(GraspController, GivesUpAfterTFailWithoutAGrasp) {
  GraspControllerConfig cfg = config_of(ControllerKind::kPartial);
  GraspController c(PlatformGeometry{}, cfg);
  RobotState s = at_home();
  SensorFrame f = empty_frame();
  f.proximity[kPalm] = 0.045;            // trigger at once
  f.tip[0] = {{0, 0, 1.0}, 0, 0, true};  // touching, so it is not an empty hand
  double trigger_time = -1;
  for (int i = 0; i < 6000 && !c.status().finished(); ++i) {
    s.time = i / 300.0;
    s.finger_qd.fill(1.0);  // fingers never settle: eq. (10) never holds
    c.update(s, f, nominal_goal());
    if (trigger_time < 0 && c.status().trigger_time >= 0) trigger_time = c.status().trigger_time;
    if (c.status().phase == GraspPhase::kRetract) {
      EXPECT_NEAR(s.time - trigger_time, cfg.reflex.t_fail, 2.0 / 300.0);
      break;
    }
  }
  EXPECT_EQ(c.status().phase, GraspPhase::kRetract);
}

// An early close: at t = 0.5 s a neighbour ahead of the left finger fires beta_occlude, then the
// forward ray clears again.
void close_early_on_occlusion(StartedController& h) {
  h.f.proximity[kFwdL] = 0.03;
  h.at(0.5);
  ASSERT_EQ(h.status().trigger, TriggerCause::kOcclude);
  h.f.proximity[kFwdL] = 0.2;
}

TEST(GraspController, AnEmptyEarlyCloseReopensAndGoesOnInsteadOfWaitingOutTFail) {
  StartedController h(ControllerKind::kFull);
  ASSERT_NO_FATAL_FAILURE(close_early_on_occlusion(h));
  // the fingers close fully and touch nothing
  for (int fi = 0; fi < 2; ++fi) {
    h.s.finger_q[fi * kFingerJointsPerFinger + kMcp] = 1.2;
    h.s.finger_q[fi * kFingerJointsPerFinger + kPip] = 1.2;
    h.s.finger_q[fi * kFingerJointsPerFinger + kDip] = 0.8;
  }
  double reopened = -1;
  for (int i = 151; i < 3000 && reopened < 0; ++i) {
    h.at(i / 300.0);
    if (h.status().phase == GraspPhase::kApproach) reopened = h.s.time;
  }
  ASSERT_GT(reopened, 0) << "an empty close must not wait out t_fail";
  EXPECT_LT(reopened - 0.5, 0.5 * h.cfg.reflex.t_fail);
  EXPECT_EQ(h.status().regrasps, 1);
  EXPECT_EQ(h.status().regrasp_kinds[0], RegraspKind::kReopen);
  EXPECT_EQ(h.status().regrasp_reasons[0], RegraspReason::kEmptyEarly);
}

// the palm's commanded sideways position (gripper +y, the left finger's side) [m]
double commanded_palm_y(const JointCommand& cmd) {
  ArmVector q;
  for (int i = 0; i < kArmJoints; ++i) q[i] = cmd.arm[i].q_des;
  return palm_pose(PlatformGeometry{}.arm, q).p.y();
}

// An occluded early close that ends empty; returns how far the commanded palm then moved
// sideways (gripper +y) in the 1.5 s after it re-opened, and the re-grasp's kind
std::pair<double, RegraspKind> sideways_after_reopen(bool reaim, double palm_reading) {
  GraspControllerConfig cfg = config_of(ControllerKind::kFull);
  cfg.grasp.reaim_blocked = reaim;
  GraspController c(PlatformGeometry{}, cfg);
  RobotState s = at_home();
  SensorFrame f = empty_frame();
  c.update(s, f, nominal_goal());
  s.time = 0.5;
  f.proximity[kFwdL] = 0.03;  // the left finger blocked, 3 cm ahead of its forward ToF
  f.proximity[kPalm] = palm_reading;
  c.update(s, f, nominal_goal());
  EXPECT_EQ(c.status().trigger, TriggerCause::kOcclude);
  f = empty_frame();
  for (int fi = 0; fi < 2; ++fi) {  // the fingers close fully and touch nothing
    s.finger_q[fi * kFingerJointsPerFinger + kMcp] = 1.2;
    s.finger_q[fi * kFingerJointsPerFinger + kPip] = 1.2;
    s.finger_q[fi * kFingerJointsPerFinger + kDip] = 0.8;
  }
  double reopened = -1, y0 = 0, y = 0;
  for (int i = 151; i < 3000; ++i) {
    s.time = i / 300.0;
    const double y_now = commanded_palm_y(c.update(s, f, nominal_goal()));
    if (reopened < 0 && c.status().phase == GraspPhase::kApproach) {
      reopened = s.time;
      y0 = y_now;
      s.finger_q.fill(0.0);  // open again: no empty-hand reading on the way on
    }
    if (reopened > 0 && s.time >= reopened + 1.5) {
      y = y_now;
      break;
    }
  }
  EXPECT_GT(reopened, 0);
  return {y - y0, c.status().regrasp_kinds[0]};
}

TEST(GraspController, ABlockedFingerWithNothingInThePalmsViewReaimsTheHandAtWhatItSaw) {
  // the open left tip stands at y = +65.8 mm and its forward ray 8 mm further out: an object
  // 3 cm ahead of that ray is centred about 74 mm to the left, and the hand steps there
  const auto [moved, kind] = sideways_after_reopen(true, 0.2);
  EXPECT_EQ(kind, RegraspKind::kReaim);
  EXPECT_NEAR(moved, 0.074, 0.01);
  // off (the default, the paper's re-grasps), or with the palm ray on something between the
  // tips, the hand goes on straight
  for (const auto& [reaim, palm] : {std::pair{false, 0.2}, std::pair{true, 0.08}}) {
    const auto [straight, reopen] = sideways_after_reopen(reaim, palm);
    EXPECT_EQ(reopen, RegraspKind::kReopen) << reaim << " " << palm;
    EXPECT_NEAR(straight, 0.0, 0.002) << reaim << " " << palm;
  }
}

TEST(GraspController, AReopenedHandOpensUnderItsGainsAndOnlyThenUnderTheFields) {
  // the blocked finger's forward ray still sees the object 5 cm ahead (within d_fwd_thresh) as
  // the hand re-opens: softened by its field while still opening, the finger would stall on its
  // joints' friction short of the open pose; it opens at full stiffness, the field after
  StartedController h(ControllerKind::kFull);
  ASSERT_NO_FATAL_FAILURE(close_early_on_occlusion(h));
  for (int fi = 0; fi < 2; ++fi) {  // the fingers close fully and touch nothing
    h.s.finger_q[fi * kFingerJointsPerFinger + kMcp] = 1.2;
    h.s.finger_q[fi * kFingerJointsPerFinger + kPip] = 1.2;
    h.s.finger_q[fi * kFingerJointsPerFinger + kDip] = 0.8;
  }
  int i = 151;
  for (; i < 3000 && h.status().phase != GraspPhase::kApproach; ++i) h.at(i / 300.0);
  ASSERT_EQ(h.status().phase, GraspPhase::kApproach);
  const double reopened = h.s.time;
  h.s.finger_q.fill(0.0);
  h.f.proximity[kFwdL] = 0.05;
  const double kp_flex = h.cfg.finger.kp_flex;
  for (; h.s.time < reopened + 1.0; ++i) {
    h.s.time = i / 300.0;
    const double kp = h.c.update(h.s, h.f, nominal_goal()).finger[kMcp].kp;
    if (h.s.time < reopened + h.cfg.grasp.regrasp_move_time - 0.01) {
      ASSERT_DOUBLE_EQ(kp, kp_flex) << "opening, t = " << h.s.time;
    } else if (h.s.time > reopened + h.cfg.grasp.regrasp_move_time + 0.01) {
      ASSERT_DOUBLE_EQ(kp, kp_flex * h.cfg.compliance.kp_scale) << "going on, t = " << h.s.time;
    }
  }
}

// A near trigger on an object 4 cm from the palm ToF, the inward rays having seen it between the
// tips (or not), then a close whose tips stay still and touch nothing: the status after 2 s.
GraspStatus untouched_close(bool inward_rays_saw_it) {
  StartedController h(ControllerKind::kFull);
  // the approach's tick sees the object first, then triggers on it
  if (inward_rays_saw_it) h.f.proximity[kInL] = h.f.proximity[kInR] = 0.03;
  h.f.proximity[kPalm] = 0.04;
  h.at(0.5);
  EXPECT_EQ(h.status().trigger, TriggerCause::kNear);
  h.f.proximity[kInL] = h.f.proximity[kInR] = 0.2;
  for (int i = 151; i < 750 && h.status().regrasps == 0; ++i) h.at(i / 300.0);
  return h.status();
}

TEST(GraspController, TipsClosedInFrontOfWhatThePalmSeesRegraspFromThePalmRay) {
  // the tips touched nothing, but the object the inward rays saw between them is in the palm
  // ray's view: it lies behind them, and the re-grasp of eq. (8) is planned on that circle
  // (16.5 mm radius here: under r_power, a pinch)
  const GraspStatus seen = untouched_close(true);
  ASSERT_EQ(seen.regrasps, 1);
  EXPECT_EQ(seen.regrasp_reasons[0], RegraspReason::kUntouchedSmall);
  EXPECT_EQ(seen.regrasp_kinds[0], RegraspKind::kPinch);
  // nothing seen between the tips: the palm ray may be on the fingers; no plan is made from
  // it, and the early close re-opens as one that stopped on contacts that place no object
  const GraspStatus unseen = untouched_close(false);
  ASSERT_EQ(unseen.regrasps, 1);
  EXPECT_EQ(unseen.regrasp_reasons[0], RegraspReason::kBlockedEarly);
}

TEST(GraspController, NoRegraspIsPlannedWhileATipIsStillClosingBelowGammaV) {
  // one tip on the object, the other still closing at about 0.08 m/s: under gamma_v (0.2 m/s),
  // so eq. (10)'s "stopped" would hold, but the attempt has not ended; it ends once both stop
  StartedController h(ControllerKind::kFull);
  ASSERT_NO_FATAL_FAILURE(close_early_on_occlusion(h));
  h.f.tip[1] = {{0, 0, 1.0}, 0, 0, true};  // the right tip touches the object
  const double moving_until = 1.5;
  double decided = -1;
  for (int i = 151; i < 900 && decided < 0; ++i) {
    h.s.time = i / 300.0;
    h.s.finger_qd.fill(0.0);
    if (h.s.time < moving_until) h.s.finger_qd[kMcp] = 0.8;  // the left finger still closing
    const GraspStatus& st = h.status();
    const double tip_speed =
        (fingertip_jacobian(PlatformGeometry{}.finger, kLeft, finger_joints(h.s.finger_q, kLeft)) *
         finger_joints(h.s.finger_qd, kLeft))
            .norm();
    if (h.s.time < moving_until) {
      ASSERT_GT(tip_speed, h.cfg.grasp.stopped_speed);
      ASSERT_LT(tip_speed, h.cfg.reflex.gamma_v);
    }
    h.c.update(h.s, h.f, nominal_goal());
    if (st.regrasps > 0 || st.phase != GraspPhase::kClosing) decided = h.s.time;
  }
  ASSERT_GT(decided, 0) << "a close whose tips stopped must end in a decision";
  EXPECT_GE(decided, moving_until) << "decided while the left tip was still closing";
  EXPECT_LT(decided - moving_until, h.cfg.grasp.settle_time + 0.05);
}

TEST(GraspController, AnArmTargetOutOfReachIsHeldAndCounted) {
  // a goal 1.5 m away: no approach is reachable, the plan runs and every held tick is reported
  GraspController c(PlatformGeometry{}, config_of(ControllerKind::kFull));
  RobotState s = at_home();
  Goal far = nominal_goal();
  far.target = {1.5, 0.0, 0.755};
  for (int i = 0; i < 900; ++i) {
    s.time = i / 300.0;
    c.update(s, empty_frame(), far);
  }
  EXPECT_EQ(c.status().plans_unreachable, 1);
  EXPECT_GT(c.status().arm_ik_held, 0);
}

// The hand's transit from a pose beside the objects (the clutter study's camera-clear pose) to
// the approach of a target on the far side, the arm following its commands exactly: before the
// straight approach the palm and the open fingertips stay behind the plane of the pre-grasp's
// tips, or above the goal's clearance height; the joint move straight there would sweep the
// hand across the objects' space.
struct TransitSweep {
  TransitPath path = TransitPath::kNone;
  double worst = -1.0;  // [m] farthest past the plane, below the clearance, before the approach
  int plans_unreachable = 0;
};

TransitSweep transit_sweep(double clear_z) {
  const PlatformGeometry geometry;
  GraspController c(geometry, config_of(ControllerKind::kFull));
  RobotState s;
  const ArmIkResult home = solve_arm_ik_horizontal(geometry.arm, {0.10, -0.35, 0.92}, -1.3);
  for (int i = 0; i < kArmJoints; ++i) s.arm_q[i] = home.q[i];
  Goal g = nominal_goal();
  g.target = {0.47, 0.20, 0.75};
  g.transit_clear_z = clear_z;
  TransitSweep out;
  double plane = 0.0;
  for (int i = 0; i < 3000 && c.status().phase == GraspPhase::kApproach; ++i) {
    s.time = i / 300.0;
    const JointCommand cmd = c.update(s, empty_frame(), g);
    if (i == 0) {
      out.path = c.status().transit;
      out.plans_unreachable = c.status().plans_unreachable;
      const double pre_x = g.target[0] - c.config().task.grasp_depth - c.status().approach_distance;
      plane = pre_x + kOpenTipX + 0.01;  // the controller's margin
    }
    for (int j = 0; j < kArmJoints; ++j) s.arm_q[j] = cmd.arm[j].q_des;
    const FramePose palm = palm_pose(geometry.arm, to_arm_vector(s.arm_q));
    const bool on_approach_line =
        std::abs(palm.p.y() - g.target[1]) < 1e-3 && std::abs(palm.p.z() - g.target[2]) < 1e-3;
    if (on_approach_line) continue;
    for (double side : {-1.0, 0.0, 1.0}) {
      const Eigen::Vector3d p =
          palm.p + palm.R * Eigen::Vector3d(std::abs(side) * kOpenTipX, side * kOpenTipY, 0.0);
      if (p.z() - 0.05 > clear_z) continue;
      out.worst = std::max(out.worst, p.x() - plane);
    }
  }
  return out;
}

TEST(GraspController, TheTransitToTheApproachNeverSweepsThroughTheObjects) {
  // with the planner's clearance height the arm goes over the objects, without one it stays
  // behind them; within 2 cm of the plane (the open tips approximated here). At the approach the
  // scenarios run (task.approach_distance 0.20 m, grasp_depth 0.1035 m) the worst is 1.86 cm; the
  // former controller-only defaults (0.15 m, 0.10 m) gave less than 1.5 cm
  const TransitSweep over = transit_sweep(0.88);
  EXPECT_EQ(over.path, TransitPath::kJointOver);
  EXPECT_LT(over.worst, 0.02);
  // without one, from this pose no path stays behind (a line passes the shoulder's axis): the
  // sweeping joint move runs and is counted, never passed off as clear
  const TransitSweep blind = transit_sweep(std::numeric_limits<double>::infinity());
  EXPECT_EQ(blind.path, TransitPath::kJointSweeping) << to_string(blind.path);
  EXPECT_EQ(blind.plans_unreachable, 1);
  EXPECT_GT(blind.worst, 0.05);
}

TEST(GraspController, TheTransportCarriesTheObjectAtTheGoalsCarryHeight) {
  // the baseline lifts after its fixed close without sensing anything; from the lift's end to
  // above the place the palm stays at the goal's carry height, then comes down to the place
  const PlatformGeometry geometry;
  GraspController c(geometry, config_of(ControllerKind::kBaseline));
  RobotState s = at_home();
  Goal g = nominal_goal();
  g.carry_clear_z = 0.92;
  double lowest = 10.0, highest = 0.0;
  bool placed = false;
  for (int i = 0; i < 6000 && !c.status().finished(); ++i) {
    s.time = i / 300.0;
    const JointCommand cmd = c.update(s, empty_frame(), g);
    for (int j = 0; j < kArmJoints; ++j) s.arm_q[j] = cmd.arm[j].q_des;
    const double z = palm_pose(geometry.arm, to_arm_vector(s.arm_q)).p.z();
    if (c.status().phase == GraspPhase::kTransport) lowest = std::min(lowest, z);
    if (c.status().phase != GraspPhase::kApproach) highest = std::max(highest, z);
    placed = placed || c.status().phase == GraspPhase::kRelease;
  }
  ASSERT_TRUE(placed);
  EXPECT_EQ(c.status().plans_unreachable, 0);
  EXPECT_GT(lowest, g.carry_clear_z - 0.002);
  EXPECT_LT(highest, g.carry_clear_z + 0.002);
}

TEST(GraspController, ABlendedCarryMovesSidewaysOnlyNearTheCarryHeight) {
  // with task.transport_blend the carry starts before the lift has ended and comes down before
  // it has arrived; minimum-jerk moves that overlap by a quarter of the shorter one leave the
  // lift at least s(3/4) = 0.896 done when the carry starts, so wherever the palm has moved
  // sideways (more than 5 mm from the lift's start or the place) it is within 10.4 % of the
  // climb below the carry height
  const PlatformGeometry geometry;
  GraspControllerConfig config = config_of(ControllerKind::kBaseline);
  config.task.transport_blend = 0.25;
  GraspController c(geometry, config);
  RobotState s = at_home();
  Goal g = nominal_goal();
  g.carry_clear_z = 0.92;
  Eigen::Vector3d lift_start = Eigen::Vector3d::Constant(std::nan(""));
  double lowest_sideways = 10.0, longest_carry = 0.0;
  bool placed = false;
  std::vector<Eigen::Vector3d> carried;
  for (int i = 0; i < 6000 && !c.status().finished(); ++i) {
    s.time = i / 300.0;
    const GraspPhase before = c.status().phase;
    const JointCommand cmd = c.update(s, empty_frame(), g);
    for (int j = 0; j < kArmJoints; ++j) s.arm_q[j] = cmd.arm[j].q_des;
    const Eigen::Vector3d p = palm_pose(geometry.arm, to_arm_vector(s.arm_q)).p;
    const GraspPhase now = c.status().phase;
    if (before != GraspPhase::kLift && now == GraspPhase::kLift) lift_start = p;
    if (now == GraspPhase::kLift || now == GraspPhase::kTransport || now == GraspPhase::kPlace) {
      carried.push_back(p);
    }
    placed = placed || now == GraspPhase::kRelease;
  }
  ASSERT_TRUE(placed);
  ASSERT_TRUE(lift_start.allFinite());
  ASSERT_GT(carried.size(), 10u);
  EXPECT_EQ(c.status().plans_unreachable, 0);
  const Eigen::Vector3d place = carried.back();
  const auto sideways = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
  };
  for (const Eigen::Vector3d& p : carried) {
    longest_carry = std::max(longest_carry, sideways(p, lift_start));
    if (sideways(p, lift_start) > 0.005 && sideways(p, place) > 0.005) {
      lowest_sideways = std::min(lowest_sideways, p.z());
    }
  }
  ASSERT_GT(longest_carry, 0.1);  // it did carry
  const double climb = g.carry_clear_z - lift_start.z();
  ASSERT_GT(climb, 0.05);
  EXPECT_GT(lowest_sideways, g.carry_clear_z - 0.104 * climb);
  // and it never stops between its ends (a rest-to-rest carry is at rest at each via point)
  double slowest = 10.0;
  const int margin = 30;  // 0.1 s at each end, where it starts from and comes to rest
  for (std::size_t k = margin + 1; k + margin < carried.size(); ++k) {
    slowest = std::min(slowest, (carried[k] - carried[k - 1]).norm() * 300.0);
  }
  EXPECT_GT(slowest, 0.02);
}

// The held object's centre (the baseline's, at the commanded grasp depth ahead of the palm) over
// the lift and the carry of a place beside the arm, as the shelf's bin is.
std::vector<Eigen::Vector3d> carried_object(const Goal& g, double& turn) {
  const PlatformGeometry geometry;
  GraspControllerConfig config = config_of(ControllerKind::kBaseline);
  config.task.transport_blend = 0.25;
  GraspController c(geometry, config);
  RobotState s = at_home();
  std::vector<Eigen::Vector3d> held;
  double first_yaw = 0.0, last_yaw = 0.0;
  for (int i = 0; i < 6000 && !c.status().finished(); ++i) {
    s.time = i / 300.0;
    const JointCommand cmd = c.update(s, empty_frame(), g);
    for (int j = 0; j < kArmJoints; ++j) s.arm_q[j] = cmd.arm[j].q_des;
    const FramePose palm = palm_pose(geometry.arm, to_arm_vector(s.arm_q));
    const GraspPhase now = c.status().phase;
    if (now != GraspPhase::kLift && now != GraspPhase::kTransport) continue;
    const double yaw = std::atan2(palm.R(1, 0), palm.R(0, 0));
    if (held.empty()) first_yaw = yaw;
    last_yaw = yaw;
    held.push_back(palm.p + config.task.grasp_depth * palm.R.col(0));
  }
  EXPECT_EQ(c.status().plans_unreachable, 0);
  turn = std::abs(last_yaw - first_yaw);
  return held;
}

// [m] the largest horizontal distance of the points from the line through the first and last
double largest_deviation(const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Vector2d a = points.front().head<2>(), b = points.back().head<2>();
  const Eigen::Vector2d u = (b - a).normalized();
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = p.head<2>() - a;
    worst = std::max(worst, std::abs(d.x() * u.y() - d.y() * u.x()));
  }
  return worst;
}

TEST(GraspController, ACarryThatTurnsKeepsTheObjectNearItsStraightLineOrPassesTheGoalsViaPoint) {
  // a palm moving straight while it turns 80+ degrees swings the object ahead of it out by
  // grasp_depth (1 - cos(turn / 2)), over 2 cm; through the object's half-way point it stays
  // within a centimetre of its line
  Goal g = nominal_goal();
  g.place = {0.02, -0.50, 0.755};
  double turn = 0.0;
  const std::vector<Eigen::Vector3d> free = carried_object(g, turn);
  ASSERT_GT(free.size(), 100u);
  ASSERT_GT(turn, 1.3) << "the carry turns towards the place beside the arm";
  EXPECT_LT(largest_deviation(free), 0.01);
  // the goal's via point (in front of a shelf's opening) is on the object's way
  g.carry_via = {0.30, -0.20};
  const std::vector<Eigen::Vector3d> via = carried_object(g, turn);
  ASSERT_GT(via.size(), 100u);
  double nearest = 1.0;
  for (const Eigen::Vector3d& p : via) {
    nearest = std::min(nearest, std::hypot(p.x() - g.carry_via[0], p.y() - g.carry_via[1]));
  }
  EXPECT_LT(nearest, 0.015);
}

TEST(GraspController, TheApproachsOwnAccelerationLimitsItsPeakSpeedAndOnlyIts) {
  // a minimum-jerk approach of d asked for 2 m/s peaks at 1.875 sqrt(a d / 5.77) under an
  // acceleration limit a, less where the fit to the joints' speed limits slows it: about
  // 0.43 m/s at the default 2 m/s^2 and 1.03 m/s at 20 here; the move to the pre-grasp keeps the
  // transport's limits
  const PlatformGeometry geometry;
  double approach_time[2] = {0, 0}, to_pregrasp[2] = {0, 0}, peaks[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    GraspControllerConfig config = config_of(ControllerKind::kBaseline);
    config.task.approach_speed = 2.0;
    config.task.approach_acceleration = k == 0 ? 2.0 : 20.0;
    GraspController c(geometry, config);
    RobotState s = at_home();
    const Goal g = nominal_goal();
    double peak = 0.0, approach_start = -1.0;
    Eigen::Vector3d last = Eigen::Vector3d::Constant(std::nan(""));
    for (int i = 0; i < 3000 && c.status().phase == GraspPhase::kApproach; ++i) {
      s.time = i / 1000.0;
      const JointCommand cmd = c.update(s, empty_frame(), g);
      for (int j = 0; j < kArmJoints; ++j) s.arm_q[j] = cmd.arm[j].q_des;
      const Eigen::Vector3d p = palm_pose(geometry.arm, to_arm_vector(s.arm_q)).p;
      // the straight approach: on the target's line, within its final 0.2 m
      const bool on_line =
          std::abs(p.y() - g.target[1]) < 1e-3 && std::abs(p.z() - g.target[2]) < 1e-3;
      if (on_line && approach_start < 0) approach_start = s.time;
      if (approach_start < 0 && last.allFinite()) to_pregrasp[k] = s.time;
      if (on_line && last.allFinite()) peak = std::max(peak, (p - last).norm() * 1000.0);
      last = p;
    }
    approach_time[k] = s.time - approach_start;
    peaks[k] = peak;
  }
  EXPECT_GT(peaks[1], 2.0 * peaks[0]);
  EXPECT_LT(approach_time[1], 0.5 * approach_time[0]);
  EXPECT_NEAR(to_pregrasp[1], to_pregrasp[0], 1e-9);
}

}  // namespace
}  // namespace rg
