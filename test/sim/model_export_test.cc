#include "sim/model_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"
#include "support/temp_dir.h"

namespace rg {
namespace {

TEST(ModelExport, TheSavedFileIsTheComposedModelWithTheCupOnTheTable) {
  Scenario s;
  s.object.offset = {0.02, -0.03};
  s.object.yaw = 0.5;
  s.object.friction = 0.7;  // set on the compiled model, so the file must carry it
  const ModelPtr m = build_model(s);
  const std::string path = rg::testing::test_root() + "/model_export_composed.xml";
  save_composed_model(m.get(), s, path);
  const ModelPtr saved = load_model_file(path);
  // (MJCF holds numbers to about 7 significant digits, hence the 1e-6 tolerances)

  EXPECT_EQ(saved->nq, m->nq);
  EXPECT_EQ(saved->nbody, m->nbody);
  EXPECT_EQ(saved->ngeom, m->ngeom);
  EXPECT_EQ(saved->nu, m->nu);
  EXPECT_DOUBLE_EQ(saved->opt.timestep, m->opt.timestep);
  EXPECT_TRUE(saved->opt.disableflags & mjDSBL_SENSOR);  // as the trials simulate it
  for (int g = 0; g < m->ngeom; ++g) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(saved->geom_size[3 * g + k], m->geom_size[3 * g + k], 1e-6) << "geom " << g;
    }
  }
  const int body = mj_name2id(saved.get(), mjOBJ_BODY, "object");
  ASSERT_GE(body, 0);
  EXPECT_NEAR(saved->body_mass[body], m->body_mass[body], 1e-6);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body) {
      EXPECT_NEAR(saved->geom_friction[3 * g], 0.7, 1e-9);
    }
  }
  // the free joint's initial pose: where a trial places the cup, standing on the table
  const double* q0 = saved->qpos0 + saved->jnt_qposadr[saved->body_jntadr[body]];
  EXPECT_NEAR(q0[0], s.task.target_xy[0] + 0.02, 1e-6);
  EXPECT_NEAR(q0[1], s.task.target_xy[1] - 0.03, 1e-6);
  EXPECT_NEAR(q0[2], s.scene.surface_z + object_bottom_depth(m.get(), body) + 1e-4, 1e-6);
  EXPECT_NEAR(2 * std::atan2(q0[6], q0[3]), 0.5, 1e-6);
}

TEST(ModelExport, AMassTheFileCannotCarryIsAConfigError) {
  Scenario s;
  s.object.scale = 1.2;  // MuJoCo would recompute the cup's mass from its geoms' own masses
  const ModelPtr m = build_model(s);
  EXPECT_THROW(
      save_composed_model(m.get(), s, rg::testing::test_root() + "/model_export_scaled.xml"),
      ConfigError);
}

TEST(ModelExport, AnUnwritablePathIsAConfigError) {
  Scenario s;
  const ModelPtr m = build_model(s);
  EXPECT_THROW(save_composed_model(m.get(), s, "/nonexistent_dir/x.xml"), IoError);
}

}  // namespace
}  // namespace rg
