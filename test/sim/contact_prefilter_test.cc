// The contact prefilter (sim/contact_prefilter.h) discards only pairs that cannot touch: the
// separating-axis test on hand-made boxes, and whole simulations whose contacts, step by step,
// are bitwise those of MuJoCo without it (a tumbling pile of every primitive on a table; a grasp
// trial of the composed model is test/trial/contact_prefilter_trial_test.cc).

#include "sim/contact_prefilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace rg {
namespace {

// Places two geoms of a tiny model and asks the filter about them.
class TwoBoxes : public ::testing::Test {
 protected:
  void SetUp() override {
    char error[256] = "";
    // unit half-size boxes, both free, far from a world geom they could meet
    const char* xml = R"(<mujoco><worldbody>
      <body><freejoint/><geom type="box" size="1 1 1"/></body>
      <body><freejoint/><geom type="box" size="1 1 1"/></body>
    </worldbody></mujoco>)";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "two_boxes.xml", static_cast<int>(std::strlen(xml)));
    const int f = mj_findFileVFS(&vfs, "two_boxes.xml");
    std::memcpy(vfs.filedata[f], xml, std::strlen(xml));
    model_ = mj_loadXML("two_boxes.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    ASSERT_NE(model_, nullptr) << error;
    data_ = mj_makeData(model_);
  }
  void TearDown() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  // the second box at (x, y, 0) turned by `yaw` about z; 1 when the filter discards the pair
  int discards(double x, double y, double yaw) {
    mj_resetData(model_, data_);
    data_->qpos[7] = x;
    data_->qpos[8] = y;
    data_->qpos[10] = std::cos(yaw / 2);
    data_->qpos[13] = std::sin(yaw / 2);
    mj_kinematics(model_, data_);
    return contact_prefilter(model_, data_, 0, 1);
  }
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

TEST_F(TwoBoxes, OverlappingOrTouchingBoxesAreKept) {
  EXPECT_EQ(discards(1.5, 0.0, 0.0), 0);
  EXPECT_EQ(discards(1.999, 0.0, 0.0), 0);
  // corner to corner: the bounding spheres overlap and so do the boxes' projections
  EXPECT_EQ(discards(1.9, 1.9, 0.0), 0);
  // turned 45 degrees, a corner of the second box reaches 1 + sqrt(2) along x
  EXPECT_EQ(discards(2.4, 0.0, M_PI / 4), 0);
}

TEST_F(TwoBoxes, SeparatedBoxesAreDiscarded) {
  EXPECT_EQ(discards(2.001, 0.0, 0.0), 1);
  // the bounding spheres (radius sqrt 3) overlap, the boxes do not
  EXPECT_EQ(discards(2.5, 0.0, 0.0), 1);
  // MuJoCo's own OBB test case: axis-aligned at (1.71, 1.71) they overlap, turned 45 degrees a
  // face of the second box separates them
  EXPECT_EQ(discards(1.71, 1.71, 0.0), 0);
  EXPECT_EQ(discards(1.71, 1.71, M_PI / 4), 1);
}

// Every contact of a step: geoms, distance, frame and position, bit for bit.
std::vector<double> contacts_of(const mjData* d) {
  std::vector<double> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    out.insert(out.end(), {static_cast<double>(c.geom1), static_cast<double>(c.geom2), c.dist});
    out.insert(out.end(), c.pos, c.pos + 3);
    out.insert(out.end(), c.frame, c.frame + 9);
  }
  return out;
}

// A pile of every primitive dropped, tumbling, onto a table box and onto each other: many pairs
// whose spheres overlap while their boxes do not, and many that touch.
TEST(ContactPrefilter, APileOfPrimitivesMakesBitwiseTheSameContacts) {
  std::string xml = R"(<mujoco><option timestep="0.002"/><worldbody>
    <geom type="box" size="0.4 0.5 0.025" pos="0 0 0.5"/>)";
  const char* shapes[] = {R"(type="sphere" size="0.03")", R"(type="capsule" size="0.02 0.05")",
                          R"(type="cylinder" size="0.03 0.04")",
                          R"(type="box" size="0.05 0.02 0.03")",
                          R"(type="ellipsoid" size="0.04 0.02 0.03")"};
  for (int i = 0; i < 15; ++i) {
    char body[256];
    std::snprintf(body, sizeof(body),
                  R"(<body pos="%.3f %.3f %.3f" euler="%d %d %d"><freejoint/><geom %s/></body>)",
                  -0.1 + 0.05 * (i % 5), -0.05 + 0.04 * (i % 3), 0.6 + 0.07 * i, 17 * i, 29 * i,
                  41 * i, shapes[i % 5]);
    xml += body;
  }
  xml += "</worldbody></mujoco>";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "pile.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "pile.xml")], xml.data(), xml.size());
  char error[256] = "";
  mjModel* m = mj_loadXML("pile.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  ASSERT_NE(m, nullptr) << error;
  mjData* with = mj_makeData(m);
  mjData* without = mj_makeData(m);
  int steps_with_contacts = 0, max_contacts = 0;
  for (int step = 0; step < 1500; ++step) {
    mjcb_contactfilter = contact_prefilter;
    mj_step(m, with);
    mjcb_contactfilter = nullptr;
    mj_step(m, without);
    ASSERT_EQ(contacts_of(with), contacts_of(without)) << "step " << step;
    steps_with_contacts += with->ncon > 0;
    max_contacts = std::max(max_contacts, with->ncon);
  }
  install_contact_prefilter();
  // the pile did land and touch
  EXPECT_GT(steps_with_contacts, 1000);
  EXPECT_GE(max_contacts, 15);
  EXPECT_EQ(std::memcmp(with->qpos, without->qpos, sizeof(mjtNum) * m->nq), 0);
  mj_deleteData(with);
  mj_deleteData(without);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace rg
