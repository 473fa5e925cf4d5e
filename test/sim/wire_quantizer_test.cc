// sim.wire_codecs: the simulation's commands and readings on the CAN wire's fixed-point grid, and
// nothing changed with it off.

#include "sim/wire_quantizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/sim_backend.h"
#include "support/home_arm.h"
#include "support/lab_drives.h"
#include "wire/quantize.h"

namespace rg {
namespace {

// `x` is a code of the field: (x - min) / step is a whole number.
void expect_on_grid(double x, hw::Range r, int bits, const char* what) {
  const double u = (x - r.min) / hw::quantum(r, bits);
  EXPECT_NEAR(u, std::round(u), 1e-6) << what << " = " << x;
}

using rg::testing::home_q;

JointCommand odd_command(const std::array<double, kArmJoints>& arm_q) {
  JointCommand c;
  for (int i = 0; i < kArmJoints; ++i) c.arm[i] = {arm_q[i] + 0.0123456789, 0.01, 20.0, 0.5, 0.3};
  for (int i = 0; i < kFingerJoints; ++i) c.finger[i] = {0.2345678901, 0.0, 2.5, 0.05, 0.0123};
  return c;
}

class WireCodecs : public ::testing::Test {
 protected:
  Scenario with(bool on) const {
    Scenario s = rg::testing::with_lab_drives(Scenario{});
    s.sim.wire_codecs = on;
    return s;
  }
  Scenario s_;
  ModelPtr m_ = build_model(s_.model.scene, {}, s_.model.timestep);
};

TEST_F(WireCodecs, OnTheCommandReachingThePdIsOnTheWireGrid) {
  const Scenario s = with(true);
  SimBackend b(m_.get(), s, 1);
  const auto q0 = home_q();
  b.reset(q0, {});
  b.activate();
  RobotState st;
  SensorFrame sf;
  ASSERT_EQ(b.read(st, sf), Status::kOk);
  const JointCommand want = odd_command(q0);
  ASSERT_EQ(b.write(want), Status::kOk) << b.fault();
  const JointCommand& got = b.latched_command();
  const WireQuantizer wire(s);
  const hw::MotorRanges& mr = wire.config().motors[0].ranges;  // default transmission 1
  const hw::GripperRanges& gr = wire.config().gripper.ranges;
  for (int i = 0; i < kArmJoints; ++i) {
    const double dq = want.arm[i].q_des - got.arm[i].q_des;
    // truncation: at most one step below, and not the requested value itself
    EXPECT_GE(dq, 0.0) << i;
    EXPECT_LT(dq, hw::quantum(mr.p, hw::kPositionBits)) << i;
    EXPECT_NE(got.arm[i].q_des, want.arm[i].q_des) << i;
    expect_on_grid(got.arm[i].q_des, mr.p, hw::kPositionBits, "arm q_des");
    expect_on_grid(got.arm[i].kp, mr.kp, hw::kFieldBits, "arm kp");
    expect_on_grid(got.arm[i].tau_ff, mr.t, hw::kFieldBits, "arm tau_ff");
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    const double dq = want.finger[i].q_des - got.finger[i].q_des;
    EXPECT_GE(dq, 0.0) << i;
    EXPECT_LT(dq, hw::quantum(gr.p, hw::kPositionBits)) << i;
    expect_on_grid(got.finger[i].q_des, gr.p, hw::kPositionBits, "finger q_des");
    expect_on_grid(got.finger[i].kd, gr.kd, hw::kFieldBits, "finger kd");
  }
  // and what the controller reads back is on the reply's grid too
  ASSERT_EQ(b.read(st, sf), Status::kOk);
  for (int i = 0; i < kArmJoints; ++i) expect_on_grid(st.arm_q[i], mr.p, 16, "arm q");
  for (int i = 0; i < kFingerJoints; ++i) expect_on_grid(st.finger_q[i], gr.p, 16, "finger q");
  for (int i = 0; i < kNumProximity; ++i) {
    EXPECT_NEAR(sf.proximity[i] * 1e3, std::round(sf.proximity[i] * 1e3), 1e-9) << "whole mm";
  }
  EXPECT_NE(st.arm_q[0], b.data()->qpos[b.map().arm_qpos[0]]);
}

TEST_F(WireCodecs, OffChangesNothing) {
  SimBackend off(m_.get(), with(false), 1), dflt(m_.get(), s_, 1);
  const auto q0 = home_q();
  RobotState a, b;
  SensorFrame fa, fb;
  for (SimBackend* k : {&off, &dflt}) {
    k->reset(q0, {});
    k->activate();
  }
  const JointCommand want = odd_command(q0);
  for (int n = 0; n < 100; ++n) {
    ASSERT_EQ(off.read(a, fa), Status::kOk);
    ASSERT_EQ(dflt.read(b, fb), Status::kOk);
    ASSERT_EQ(off.write(want), Status::kOk);
    ASSERT_EQ(dflt.write(want), Status::kOk);
  }
  // the PD sees exactly the request (all inside the joint limits), the reads are the model's
  for (int i = 0; i < kArmJoints; ++i) {
    EXPECT_EQ(off.latched_command().arm[i].q_des, want.arm[i].q_des) << i;
    EXPECT_EQ(a.arm_q[i], b.arm_q[i]) << i;
    EXPECT_EQ(a.arm_tau[i], b.arm_tau[i]) << i;
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    EXPECT_EQ(off.latched_command().finger[i].q_des, want.finger[i].q_des) << i;
    EXPECT_EQ(a.finger_q[i], b.finger_q[i]) << i;
  }
  ASSERT_EQ(off.read(a, fa), Status::kOk);
  for (int i = 0; i < kArmJoints; ++i)
    EXPECT_EQ(a.arm_q[i], off.data()->qpos[off.map().arm_qpos[i]]);
}

TEST_F(WireCodecs, EveryClampIsCountedPerTickAndNoneWithTheCodecsOff) {
  const auto q0 = home_q();
  JointCommand want;
  for (int i = 0; i < kArmJoints; ++i) want.arm[i] = {q0[i], 0.0, 20.0, 0.5, 0.0};
  for (int i = 0; i < kFingerJoints; ++i) want.finger[i] = {0.2, 0.0, 2.5, 0.05, 0.0};
  // the closing reflex's feed-forward on both MCPs, past the board's +-1.44 N m field
  want.finger[kLeft * kFingerJointsPerFinger + kMcp].tau_ff = 2.8;
  want.finger[kRight * kFingerJointsPerFinger + kMcp].tau_ff = 2.8;
  for (bool on : {true, false}) {
    SimBackend b(m_.get(), with(on), 1);
    b.reset(q0, {});
    b.activate();
    RobotState st;
    SensorFrame sf;
    for (int tick = 0; tick < 5; ++tick) {
      ASSERT_EQ(b.read(st, sf), Status::kOk);
      ASSERT_EQ(b.write(want), Status::kOk) << b.fault();
    }
    const hw::ClampCounts& n = b.wire_clamps();
    if (on) {
      EXPECT_EQ(n[hw::ClampKind::kFingerTorque], 2u * 5u);  // two fields, five ticks
      EXPECT_EQ(n.total(), 2u * 5u) << hw::clamp_counts_text(n);
      EXPECT_DOUBLE_EQ(b.latched_command().finger[kMcp].tau_ff, 1.44);  // what the board got
    } else {
      EXPECT_EQ(n.total(), 0u) << hw::clamp_counts_text(n);
      EXPECT_EQ(b.latched_command().finger[kMcp].tau_ff, 2.8);
    }
    b.reset(q0, {});  // a new trial counts from zero
    EXPECT_EQ(b.wire_clamps().total(), 0u);
  }
}

TEST(WireQuantizer, SaturatesWhatTheWireCannotCarry) {
  const Scenario s = rg::testing::with_lab_drives(Scenario{});
  const WireQuantizer wire(s);
  JointCommand c;
  // the drive's kd field spans 0..max(5, the scenario's kd): j5 (kd 1) saturates at 5, j1 at
  // its scenario kd of 12
  c.arm[4] = {0.1, 0.0, 300.0, 12.0, 0.0};
  c.arm[0] = {0.1, 0.0, 300.0, 25.0, 0.0};
  c.finger[0] = {0.1, 0.0, 50.0, 0.05, 0.0};  // kp above the board's 500 / KP_SCALE = 10
  const JointCommand q = wire.command(c);
  EXPECT_NEAR(q.arm[4].kd, 5.0, 1e-12);
  EXPECT_NEAR(q.arm[0].kd, s.arm.kd[0], 1e-12);
  EXPECT_NEAR(q.finger[0].kp, 10.0, 1e-12);
}

}  // namespace
}  // namespace rg
