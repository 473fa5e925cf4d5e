#include "sim/sim_backend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/gravity_compensation.h"
#include "support/home_arm.h"

namespace rg {
namespace {

using rg::testing::home_q;

// The arm held at `arm_q` with gravity compensation, the fingers at `finger_q`.
JointCommand hold(const Scenario& s, const std::array<double, kArmJoints>& arm_q,
                  const std::array<double, kFingerJoints>& finger_q, const RobotState& state) {
  JointCommand c;
  const ArmVector tau_g = gravity_torques(PlatformGeometry{}.arm, to_arm_vector(state.arm_q));
  for (int i = 0; i < kArmJoints; ++i) {
    c.arm[i] = {arm_q[i], 0, s.arm.kp[i], s.arm.kd[i], tau_g[i]};
  }
  for (int i = 0; i < kFingerJoints; ++i) {
    const bool abd = i % kFingerJointsPerFinger == kAbd;
    c.finger[i] = {finger_q[i], 0, abd ? s.finger.kp_abd : s.finger.kp_flex, s.finger.kd, 0};
  }
  return c;
}

class SimBackendTest : public ::testing::Test {
 protected:
  Scenario s_;
  ModelPtr m_ = build_model(s_.model.scene, {}, s_.model.timestep);
};

struct StepResponse {
  double overshoot = 0;    // [fraction of the step] beyond the target
  double final_error = 0;  // [rad]
};

StepResponse finger_step(const Scenario& s, const mjModel* m, int joint, double step) {
  SimBackend b(m, s, 1);
  const auto arm_q = home_q();
  b.reset(arm_q, {});
  b.activate();
  std::array<double, kFingerJoints> target{};
  target[joint] = step;
  RobotState st;
  SensorFrame sf;
  StepResponse r;
  while (b.read(st, sf) == Status::kOk && st.time < 1.0) {
    r.overshoot = std::max(r.overshoot, (st.finger_q[joint] - step) / step);
    EXPECT_EQ(b.write(hold(s, arm_q, target, st)), Status::kOk) << b.fault();
  }
  r.final_error = std::abs(st.finger_q[joint] - step);
  return r;
}

// Documented bound (models/README.md): with kd 0.05 plus the joint's own damping 0.1 against the
// 0.0022 kg m^2 rotor inertia, a flexion joint is about critically damped (zeta ~ 1), so a step
// overshoots by less than 2%; it settles to within the friction-loss deadband
// (frictionloss / kp = 0.04 / 2.5 = 0.016 rad).
TEST_F(SimBackendTest, FingerStepSettlesWithoutOvershoot) {
  for (int joint : {1, 2, 3, 5}) {  // l_mcp, l_pip, l_dip, r_mcp
    const StepResponse r = finger_step(s_, m_.get(), joint, 0.4);
    EXPECT_LT(r.overshoot, 0.02) << joint;
    EXPECT_LT(r.final_error, 0.04 / s_.finger.kp_flex + 1e-3) << joint;
  }
}

// The arm's elbow stepping 0.1 rad with gravity compensation: overshoot below 10% (the default
// gains give zeta ~ 0.7 on the elbow with the gripper attached) and settled within 5 mrad.
TEST_F(SimBackendTest, ArmStepSettlesWithBoundedOvershoot) {
  SimBackend b(m_.get(), s_, 1);
  const auto q0 = home_q();
  b.reset(q0, {});
  b.activate();
  auto target = q0;
  target[3] += 0.1;
  RobotState st;
  SensorFrame sf;
  double overshoot = 0;
  while (b.read(st, sf) == Status::kOk && st.time < 1.5) {
    overshoot = std::max(overshoot, (st.arm_q[3] - target[3]) / 0.1);
    ASSERT_EQ(b.write(hold(s_, target, {}, st)), Status::kOk) << b.fault();
  }
  EXPECT_LT(overshoot, 0.10);
  EXPECT_NEAR(st.arm_q[3], target[3], 0.005);
}

TEST_F(SimBackendTest, ControllerRatesAdvanceSimulatedTime) {
  for (double hz : {30.0, 300.0, 1000.0}) {
    Scenario s = s_;
    s.rates.controller_hz = hz;
    SimBackend b(m_.get(), s, 1);
    b.reset(home_q(), {});
    b.activate();
    RobotState st;
    SensorFrame sf;
    int ticks = 0;
    while (b.read(st, sf) == Status::kOk && ticks < static_cast<int>(hz)) {
      ASSERT_EQ(b.write(hold(s, home_q(), {}, st)), Status::kOk);
      ++ticks;
    }
    b.read(st, sf);
    EXPECT_NEAR(st.time, 1.0, 0.0011) << hz;  // one second, to the physics step
  }
}

TEST_F(SimBackendTest, SameSeedSameTrajectoryBitForBit) {
  Scenario s = s_;
  s.sensors.tof_noise_std = 0.002;
  s.sensors.force_noise_std = 0.05;
  auto run = [&](std::uint64_t seed) {
    SimBackend b(m_.get(), s, seed);
    b.reset(home_q(), {});
    b.activate();
    std::vector<double> trace;
    RobotState st;
    SensorFrame sf;
    std::array<double, kFingerJoints> fingers{};
    while (b.read(st, sf) == Status::kOk && st.time < 0.5) {
      // a command that depends on the (noisy) sensors, so noise reaches the trajectory
      fingers[kMcp] = 0.5 * sf.proximity[kInL];
      b.write(hold(s, home_q(), fingers, st));
      trace.insert(trace.end(), st.finger_q.begin(), st.finger_q.end());
      trace.insert(trace.end(), sf.proximity.begin(), sf.proximity.end());
    }
    return trace;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);  // bit for bit
  EXPECT_FALSE(a == c);
}

TEST_F(SimBackendTest, NonFiniteCommandIsRejected) {
  SimBackend b(m_.get(), s_, 1);
  b.reset(home_q(), {});
  b.activate();
  RobotState st;
  SensorFrame sf;
  b.read(st, sf);
  JointCommand c = hold(s_, home_q(), {}, st);
  c.finger[2].tau_ff = std::nan("");
  EXPECT_EQ(b.write(c), Status::kError);
  EXPECT_NE(b.fault().find("non-finite"), std::string::npos);
}

TEST_F(SimBackendTest, MujocoWarningBecomesASimulationFault) {
  // the PD torques are clamped to the motors' limits, so no gain makes the robot itself blow up;
  // inject the kind of state a diverging simulation reaches instead
  SimBackend b(m_.get(), s_, 1);
  b.reset(home_q(), {});
  b.activate();
  RobotState st;
  SensorFrame sf;
  b.read(st, sf);
  ASSERT_EQ(b.write(hold(s_, home_q(), {}, st)), Status::kOk);
  b.mutable_data()->qvel[0] = 1e300;
  EXPECT_EQ(b.write(hold(s_, home_q(), {}, st)), Status::kError);
  EXPECT_NE(b.fault().find("mjWARN_BADQ"), std::string::npos) << b.fault();
  EXPECT_EQ(b.read(st, sf), Status::kError);  // the fault sticks
}

}  // namespace
}  // namespace rg
