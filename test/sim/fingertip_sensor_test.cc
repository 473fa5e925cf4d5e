#include "sim/fingertip_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/inline_model.h"

namespace rg {
namespace {

// A fixed fingertip sphere (r = 10 mm) with a weight of known mass resting on it, free to move
// only vertically: at rest the contact force is exactly m g at the sphere's top.
constexpr double kMass = 0.5;

struct Reading {
  TipMeasurement tip;
  Eigen::Vector3d up_in_tip_frame;
};

Reading press(const std::string& site_orientation) {
  const std::string xml = R"(<mujoco><option timestep="0.001" cone="elliptic" impratio="10"/>
    <worldbody>
      <geom name="tip" type="sphere" size="0.01" friction="1 0.005 0.0001"/>
      <site name="tip_site" )" +
                          site_orientation + R"(/>
      <body name="weight" pos="0 0 0.0205">
        <joint type="slide" axis="0 0 1" damping="5"/>
        <geom type="box" size="0.02 0.02 0.01" mass=")" +
                          std::to_string(kMass) + R"("/>
      </body>
    </worldbody></mujoco>)";
  ModelPtr m = testing::load_inline(xml);
  DataPtr d(mj_makeData(m.get()));
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());
  mj_forward(m.get(), d.get());
  testing::expect_no_warnings(d.get());
  PlatformMap map;
  map.tip_geom = {mj_name2id(m.get(), mjOBJ_GEOM, "tip"), -1};
  map.tip_site = {mj_name2id(m.get(), mjOBJ_SITE, "tip_site"), -1};
  Reading r;
  r.tip = measure_fingertip(m.get(), d.get(), map, 0, 0.05);
  const mjtNum* R = d->site_xmat + 9 * map.tip_site[0];
  r.up_in_tip_frame = Eigen::Vector3d(R[6], R[7], R[8]);  // row z of R = world z in site frame
  return r;
}

TEST(FingertipSensor, ReadsAKnownNormalForceWithinFivePercent) {
  const Reading r = press("zaxis=\"0 0 1\"");
  const double weight = kMass * 9.81;
  EXPECT_TRUE(r.tip.contact.in_contact);
  EXPECT_NEAR(r.tip.contact.force[2], weight, 0.05 * weight);  // pressing reads fz > 0
  EXPECT_NEAR(r.tip.contact.force[0], 0.0, 0.05 * weight);
  EXPECT_NEAR(r.tip.contact.force[1], 0.0, 0.05 * weight);
  EXPECT_NEAR(r.tip.contact.theta, 0.0, 1e-3);
  EXPECT_NEAR(r.tip.contact.phi, 0.0, 1e-3);
}

TEST(FingertipSensor, ContactLocationFollowsTheFrameConvention) {
  // tilt the fingertip frame so the top of the sphere is at a known (theta, phi)
  for (const char* axes :
       {"euler=\"0 0.5 0\"", "euler=\"0 -0.8 0\"", "euler=\"0.4 0 0\"", "euler=\"0.3 0.6 0.2\""}) {
    const Reading r = press(axes);
    const Eigen::Vector3d n = r.up_in_tip_frame;
    EXPECT_NEAR(r.tip.contact.theta, std::atan2(n.x(), n.z()), 0.02) << axes;  // ~1 degree
    EXPECT_NEAR(r.tip.contact.phi, std::asin(n.y()), 0.02) << axes;
    // the force is along the normal whatever the frame: all of it in fz
    EXPECT_NEAR(r.tip.contact.force[2], kMass * 9.81, 0.05 * kMass * 9.81) << axes;
  }
}

TEST(FingertipSensor, NoContactReadsZero) {
  const std::string xml = R"(<mujoco><worldbody>
      <geom name="tip" type="sphere" size="0.01"/><site name="tip_site"/>
    </worldbody></mujoco>)";
  ModelPtr m = testing::load_inline(xml);
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  PlatformMap map;
  map.tip_geom = {0, -1};
  map.tip_site = {0, -1};
  const TipMeasurement t = measure_fingertip(m.get(), d.get(), map, 0, 0.05);
  EXPECT_FALSE(t.contact.in_contact);
  EXPECT_EQ(t.force_norm, 0.0);
}

TEST(FingertipSensor, AnglesRoundTrip) {
  for (double theta : {-1.2, 0.0, 0.7}) {
    for (double phi : {-0.5, 0.0, 0.9}) {
      double n[3], th, ph;
      angles_to_direction(theta, phi, n);
      direction_to_angles(n, th, ph);
      EXPECT_NEAR(th, theta, 1e-12);
      EXPECT_NEAR(ph, phi, 1e-12);
    }
  }
}

}  // namespace
}  // namespace rg
