// Which objects have an upright (trial/object_upright.h): the shelf's objects as their model
// files build them, the apple the only one without.

#include "trial/object_upright.h"

#include <gtest/gtest.h>

#include <string>

namespace rg {
namespace {

class ObjectModels : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string xml = "<mujoco><worldbody>";
    for (const char* kind : {"cup", "apple", "can", "bowl", "coffee"}) {
      xml += std::string("<body name=\"") + kind + "\"><freejoint/><include file=\"" +
             RG_SOURCE_DIR + "/models/objects/" + kind + ".xml\"/></body>";
    }
    xml += "</worldbody></mujoco>";
    char error[512] = "";
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    mj_makeEmptyFileVFS(&vfs, "objects.xml", static_cast<int>(xml.size()));
    const int f = mj_findFileVFS(&vfs, "objects.xml");
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[f]));
    model_ = mj_loadXML("objects.xml", &vfs, error, sizeof(error));
    mj_deleteVFS(&vfs);
    ASSERT_NE(model_, nullptr) << error;
  }
  void TearDown() override { mj_deleteModel(model_); }
  bool upright(const char* kind) const {
    return has_upright(model_, mj_name2id(model_, mjOBJ_BODY, kind));
  }
  mjModel* model_ = nullptr;
};

TEST_F(ObjectModels, EveryShelfObjectButTheAppleHasAnUpright) {
  // the cup's base rim of small spheres and the apple's small foot box do not decide
  EXPECT_TRUE(upright("cup"));
  EXPECT_TRUE(upright("can"));
  EXPECT_TRUE(upright("bowl"));
  EXPECT_TRUE(upright("coffee"));
  EXPECT_FALSE(upright("apple"));
}

}  // namespace
}  // namespace rg
