// README "Run your own object": a model file added under models/objects/ is an object.kind like
// the shipped ones (here in a copy of the data root, RG_DATA_DIR), and a name that is no model
// file is refused in one line naming the file that was looked for.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/cli_runner.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rg::testing::CliResult;
using rg::testing::run_cli_env;

TEST(OwnObject, AModelAddedUnderModelsObjectsRunsLikeTheShippedOnes) {
  const fs::path root = rg::testing::empty_dir("data");
  fs::copy(fs::path(RG_SOURCE_DIR) / "models", root / "models", fs::copy_options::recursive);
  // a new kind: here the cup's file under another name (README: copy one and change its geoms)
  fs::copy_file(root / "models/objects/cup.xml", root / "models/objects/mug.xml");
  const std::string scenario = std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml";
  const CliResult r = run_cli_env("RG_DATA_DIR=" + root.string(),
                                  "run --scenario " + scenario +
                                      " --set object.kind=mug --set pose.baseline_object_width=0.08"
                                      " --set controller.kind=full");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("outcome: "), std::string::npos) << r.out;

  const CliResult missing = run_cli_env("RG_DATA_DIR=" + root.string(),
                                        "run --scenario " + scenario + " --set object.kind=teapot");
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_NE(missing.err.find("object.kind: file not found: 'models/objects/teapot.xml'"),
            std::string::npos)
      << missing.err;
  const CliResult bad = run_cli_env("RG_DATA_DIR=" + root.string(),
                                    "run --scenario " + scenario + " --set object.kind=../cup");
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("is not a model name"), std::string::npos) << bad.err;
}

}  // namespace
