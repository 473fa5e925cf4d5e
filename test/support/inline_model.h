#pragma once
// Small MJCF strings compiled in memory for unit tests, and a check that a run raised no
// MuJoCo warning.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

#include "sim/scene_builder.h"

namespace rg::testing {

inline ModelPtr load_inline(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "inline.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "inline.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("inline.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  EXPECT_NE(m, nullptr) << error;
  return ModelPtr(m);
}

inline void expect_no_warnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "warning " << i;
}

}  // namespace rg::testing
