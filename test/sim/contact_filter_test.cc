// The contact filter of the scenes (models/README.md, "Contact filtering"): the floor and the
// table legs (contype bit 2) never collide with the robot, still collide with the objects, and
// the robot cannot reach the floor at all, so filtering that pair changes no contact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/scene_builder.h"

namespace rg {
namespace {

bool collide(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
         (m->geom_contype[b] & m->geom_conaffinity[a]);
}
bool is_robot(const mjModel* m, int g) { return m->geom_contype[g] == 2; }
double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// An upper bound of how far any point of geom g can be from the origin of body `root` whatever
// the joints do: each body's offset and twice its joints' anchors (a hinge turns the body about
// its anchor), then the geom's offset and bounding radius.
double reach_bound(const mjModel* m, int g, int root) {
  double r = norm3(m->geom_pos + 3 * g) + m->geom_rbound[g];
  for (int b = m->geom_bodyid[g]; b != root && b > 0; b = m->body_parentid[b]) {
    r += norm3(m->body_pos + 3 * b);
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << "a slide joint would need its range here";
      r += 2 * norm3(m->jnt_pos + 3 * j);
    }
  }
  return r;
}

class SceneContactFilter : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneContactFilter, FloorAndLegsMeetObjectsButNeverTheRobot) {
  ModelPtr model = build_model(GetParam(), {ObjectSpec{"object", "cup"}}, 0.001);
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  int filtered = 0;
  for (int w = 0; w < m->ngeom; ++w) {
    if (m->geom_bodyid[w] != 0 || m->geom_contype[w] != 4) continue;
    ++filtered;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == 0 || m->geom_contype[g] == 0) continue;
      const std::string name = mj_id2name(m, mjOBJ_GEOM, w);
      if (is_robot(m, g)) {
        EXPECT_FALSE(collide(m, w, g)) << name;
      } else {
        EXPECT_TRUE(collide(m, w, g)) << name << " must still hold the objects";
      }
    }
  }
  EXPECT_GE(filtered, 1);
}

TEST_P(SceneContactFilter, NoRobotGeomCanReachTheFloor) {
  ModelPtr model = build_model(GetParam(), {}, 0.001);
  ASSERT_TRUE(model);
  const mjModel* m = model.get();
  const int link1 = mj_name2id(m, mjOBJ_BODY, "link1");
  ASSERT_GE(link1, 0);
  ASSERT_EQ(m->body_parentid[link1], 0) << "link1 is fixed to the world on the pedestal";
  const double shoulder_z = m->body_pos[3 * link1 + 2];
  double reach = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!is_robot(m, g) || m->geom_bodyid[g] == 0) continue;
    reach = std::max(reach, reach_bound(m, g, link1));
  }
  std::printf("robot reach bound %.3f m about link1 at z %.3f m\n", reach, shoulder_z);
  // the floor is z = 0; the whole reach sphere about link1 stays above it with room to spare
  EXPECT_LT(reach, shoulder_z - 0.05) << "reach " << reach << " m, link1 at " << shoulder_z;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneContactFilter,
                         ::testing::Values("models/scenes/table.xml",
                                           "models/scenes/table_unstable.xml",
                                           "models/scenes/shelf.xml"));

}  // namespace
}  // namespace rg
