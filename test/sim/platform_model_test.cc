// The platform model against the boundary: names, order and counts the backend relies on, and a
// healthy load (no MuJoCo warning while it settles).

#include <gtest/gtest.h>

#include "core/error.h"
#include "sim/platform_map.h"
#include "sim/scene_builder.h"

namespace rg {
namespace {

TEST(PlatformModel, LoadsWithTheBoundaryCountsAndOrder) {
  ModelPtr m = build_model("models/scenes/table.xml", {}, 0.001);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->njnt, kArmJoints + kFingerJoints);
  EXPECT_EQ(m->nu, kArmJoints + kFingerJoints);
  EXPECT_EQ(m->ntendon, kFingerJoints);
  EXPECT_EQ(m->nsensor, kNumProximity);
  const PlatformMap map = map_platform(m.get(), "table.xml");
  // joint order in the model equals the boundary order
  for (int i = 0; i < kArmJoints; ++i) EXPECT_EQ(map.arm_qpos[i], i);
  for (int i = 0; i < kFingerJoints; ++i) EXPECT_EQ(map.finger_qpos[i], kArmJoints + i);
  // rangefinders in eq. (2) order
  for (int i = 0; i < kNumProximity; ++i) {
    EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_SENSOR, i), kTofSiteNames[i]);
    EXPECT_EQ(m->sensor_type[i], mjSENS_RANGEFINDER);
  }
}

TEST(PlatformModel, GripperWeighsAboutOnePointTwoKilograms) {
  ModelPtr m = build_model("models/scenes/table.xml", {}, 0.001);
  const PlatformMap map = map_platform(m.get(), "table.xml");
  EXPECT_NEAR(m->body_subtreemass[map.gripper_body], 1.2, 0.05);
}

TEST(PlatformModel, CableCouplingIsLowerTriangularWithUnitDiagonal) {
  ModelPtr m = build_model("models/scenes/table.xml", {}, 0.001);
  const PlatformMap map = map_platform(m.get(), "table.xml");
  for (int f = 0; f < 2; ++f) {
    const Eigen::Matrix4d& r = map.coupling[f];
    for (int i = 0; i < 4; ++i) {
      EXPECT_DOUBLE_EQ(r(i, i), 1.0);
      for (int j = i + 1; j < 4; ++j) EXPECT_EQ(r(i, j), 0.0);  // distal never moves proximal
    }
    EXPECT_GT(r(kDip, kMcp), 0.0);  // proximal motion changes the distal cable's length
    EXPECT_TRUE((r.transpose() * map.coupling_inv_t[f]).isIdentity(1e-12));
  }
}

TEST(PlatformModel, EveryObjectSettlesWithoutWarnings) {
  for (const char* kind : {"cup", "apple", "can", "bowl", "coffee"}) {
    ModelPtr m = build_model("models/scenes/table.xml", {{"object", kind}}, 0.001);
    DataPtr d(mj_makeData(m.get()));
    const int body = mj_name2id(m.get(), mjOBJ_BODY, "object");
    const int adr = m->jnt_qposadr[m->body_jntadr[body]];
    // beside the arm's plane: the unpowered arm falls onto the table at y = 0
    d->qpos[adr] = 0.55;
    d->qpos[adr + 1] = 0.35;
    d->qpos[adr + 2] = 0.70 + object_bottom_depth(m.get(), body) + 1e-4;
    for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());
    for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << kind << " " << w;
    // at rest on the table: within 2 mm of where it was put, not sliding
    EXPECT_NEAR(d->qpos[adr], 0.55, 0.002) << kind;
    EXPECT_NEAR(d->qpos[adr + 2], 0.70 + object_bottom_depth(m.get(), body), 0.002) << kind;
  }
}

TEST(PlatformModel, UnknownObjectAndMissingSceneAreConfigErrors) {
  EXPECT_THROW(build_model("models/scenes/nope.xml", {}, 0.001), ConfigError);
  EXPECT_THROW(build_model("models/scenes/table.xml", {{"object", "anvil"}}, 0.001), ConfigError);
}

}  // namespace
}  // namespace rg
