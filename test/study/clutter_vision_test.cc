// The clutter study's perception: depth trimming, and the planner's target of an object alone on
// the shelf against the simulation's ground truth.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "control/arm_ik.h"
#include "render/gl_context.h"
#include "scenario/scenario_loader.h"
#include "sim/data_paths.h"
#include "sim/sim_backend.h"
#include "study/clutter_planner.h"
#include "study/clutter_scene.h"
#include "vision/simulated_detector.h"

namespace rg {
namespace {

TEST(TrimDepthTails, DropsExactlyTheTenPercentTails) {
  for (int n : {100, 37, 10, 9, 1}) {
    std::vector<DepthSample> s;
    // depths in scrambled order, distinct
    for (int i = 0; i < n; ++i) s.push_back({static_cast<float>((i * 7919) % n), i, 0});
    trim_depth_tails(s, 0.10);
    const int drop = static_cast<int>(std::floor(0.10 * n));
    ASSERT_EQ(static_cast<int>(s.size()), n - 2 * drop) << n;
    for (int i = 0; i < static_cast<int>(s.size()); ++i) {
      EXPECT_EQ(s[i].depth, static_cast<float>(drop + i)) << "n=" << n << " i=" << i;
    }
  }
}

TEST(TrimDepthTails, TiesAreBrokenByPixelSoTheResultIsExact) {
  std::vector<DepthSample> s;
  for (int i = 0; i < 20; ++i) s.push_back({1.0f, 19 - i, 0});
  trim_depth_tails(s, 0.10);
  ASSERT_EQ(s.size(), 16u);
  EXPECT_EQ(s.front().u, 2);
  EXPECT_EQ(s.back().u, 17);
}

class ClutterVisionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl_ = std::make_unique<GlContext>(GlBackend::kOsmesa); }
  static void TearDownTestSuite() { gl_.reset(); }
  static std::unique_ptr<GlContext> gl_;
};
std::unique_ptr<GlContext> ClutterVisionTest::gl_;

TEST_F(ClutterVisionTest, TargetOfAnObjectAloneIsItsCentre) {
  Scenario s = load_scenario(data_root() + "/scenarios/clutter_shelf.yaml", {});
  s.clutter.pool_per_kind = 1;
  s.clutter.count = 1;
  const ModelPtr model = build_clutter_model(s);
  ClutterScene scene(model.get(), s.clutter, s.scene.surface_z);
  std::map<int, std::string> labels;
  for (const ClutterObject& o : scene.objects()) labels[o.body] = o.kind;
  SimulatedDetector detector(labels, {0.0, 0.0, 0.0, 50, 1});
  CameraConfig cc;
  RgbdCamera camera(model.get(), "d435i", cc);
  RgbdFrame frame;
  std::vector<Detection> detections;
  const ArmIkResult home = solve_arm_ik_horizontal(
      PlatformGeometry{}.arm, Eigen::Vector3d(s.arm.home_palm.data()), s.arm.home_yaw);
  ASSERT_TRUE(home.success);
  std::array<double, kArmJoints> home_q{};
  for (int j = 0; j < kArmJoints; ++j) home_q[j] = home.q[j];
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    // (the arm waits in its home pose by the bin, as for every image)
    for (const auto& xy : {std::array<double, 2>{0.50, 0.0}, {0.58, 0.10}, {0.46, -0.12}}) {
      SimBackend backend(model.get(), s, 1);
      backend.reset(home_q, {});
      scene.park_all(backend.mutable_data());
      const ClutterObject& o = scene.objects()[i];
      backend.place_object(o.name, xy[0], xy[1], 0.3, s.scene.surface_z);
      mj_forward(model.get(), backend.mutable_data());
      camera.capture(backend.data(), frame);
      detector.detect(frame, detections);
      ASSERT_EQ(detections.size(), 1u) << o.kind;
      const PlannedGrasp plan =
          plan_clutter_grasp(frame, detections, s.clutter, scene.bin(), scene.shelf(), 1);
      ASSERT_TRUE(plan.valid);
      const Pose3 truth = backend.body_pose(o.body);
      const Eigen::Vector3d e = plan.centre - Eigen::Vector3d(truth.pos.data());
      std::printf("%-6s at (%.2f, %.2f): error (%+.1f, %+.1f, %+.1f) mm, %d of %d pixels\n",
                  o.kind.c_str(), xy[0], xy[1], e.x() * 1e3, e.y() * 1e3, e.z() * 1e3,
                  plan.estimate.kept, plan.estimate.pixels);
      // noise off: what is left is the estimator's own bias (top surface seen from one side)
      EXPECT_LT(std::hypot(e.x(), e.y()), 0.010) << o.kind;
      EXPECT_LT(std::abs(e.z()), 0.010) << o.kind;
      // the arm swings over the object's top, 3 cm above it (within a centimetre)
      const double top = s.scene.surface_z + class_shape(o.kind).height;
      EXPECT_NEAR(plan.goal.transit_clear_z, top + 0.03, 0.01) << o.kind;
    }
  }
}

}  // namespace
}  // namespace rg
