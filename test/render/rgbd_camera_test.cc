// The simulated RGB-D camera against scenes whose geometry is known exactly.

#include "render/rgbd_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "core/error.h"
#include "render/gl_context.h"
#include "support/inline_model.h"

namespace rg {
namespace {

class CameraTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { gl_ = std::make_unique<GlContext>(GlBackend::kOsmesa); }
  static void TearDownTestSuite() { gl_.reset(); }
  static std::unique_ptr<GlContext> gl_;
};
std::unique_ptr<GlContext> CameraTest::gl_;

// a floor plane, a camera `height` above it looking straight down, and three free objects
std::string scene_xml(double height) {
  return R"(<mujoco><statistic extent="1" center="0 0 0"/><worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="10 10 0.1" rgba="0.8 0.8 0.8 1"/>
    <camera name="down" pos="0 0 )" +
         std::to_string(height) + R"(" xyaxes="1 0 0 0 1 0"/>
    <body name="box" pos="0.25 0.05 0.04" euler="0 0 0.3"><freejoint/>
      <geom name="box_geom" type="box" size="0.06 0.04 0.04" rgba="1 0 0 1"/></body>
    <body name="ball" pos="-0.2 0.1 0.05"><freejoint/>
      <geom name="ball_geom" type="sphere" size="0.05" rgba="0 1 0 1"/></body>
    <body name="can" pos="0 -0.25 0.06"><freejoint/>
      <geom name="can_geom" type="cylinder" size="0.035 0.06" rgba="0 0 1 1"/></body>
  </worldbody></mujoco>)";
}

CameraConfig small_config() {
  CameraConfig c;
  c.intrinsics = {160, 120, 150.0, 150.0, 79.5, 59.5};
  return c;
}

TEST_F(CameraTest, DefaultsAreTheD435iColourStream) {
  const CameraConfig c;
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.intrinsics.height, 480);
  EXPECT_NEAR(fovy_deg(c.intrinsics), 42.6, 0.5);  // D435i colour VFOV ~42 deg
}

TEST_F(CameraTest, PlaneAtKnownDistanceHasThatDepthEverywhere) {
  for (double height : {0.5, 2.0}) {
    // the floor alone: the objects would hide it
    auto m = testing::load_inline(R"(<mujoco><statistic extent="1" center="0 0 0"/><worldbody>
        <geom type="plane" size="10 10 0.1"/>
        <camera name="down" pos="0 0 )" +
                                  std::to_string(height) +
                                  R"(" xyaxes="1 0 0 0 1 0"/></worldbody></mujoco>)");
    DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    RgbdCamera camera(m.get(), "down", small_config());
    RgbdFrame f;
    camera.capture(d.get(), f);
    ASSERT_EQ(f.depth.size(), 160u * 120u);
    double worst = 0;
    for (float z : f.depth) worst = std::fmax(worst, std::fabs(z - height) / height);
    EXPECT_LT(worst, 0.01) << "height " << height;
  }
}

TEST_F(CameraTest, DepthNoiseGrowsWithDistanceAndIsSeeded) {
  auto m = testing::load_inline(R"(<mujoco><statistic extent="1" center="0 0 0"/><worldbody>
      <geom type="plane" size="10 10 0.1"/>
      <camera name="down" pos="0 0 1.5" xyaxes="1 0 0 0 1 0"/></worldbody></mujoco>)");
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  CameraConfig c = small_config();
  c.noise = DepthNoise::d435i();
  c.segmentation = false;
  RgbdCamera a(m.get(), "down", c), b(m.get(), "down", c);
  RgbdFrame fa, fb;
  a.capture(d.get(), fa);
  b.capture(d.get(), fb);
  EXPECT_EQ(fa.depth, fb.depth);  // same seed, same noise
  double sum = 0, sum2 = 0;
  for (float z : fa.depth) {
    sum += z - 1.5;
    sum2 += (z - 1.5) * (z - 1.5);
  }
  const double n = static_cast<double>(fa.depth.size());
  const double expected = c.noise.quadratic * 1.5 * 1.5;
  EXPECT_NEAR(sum / n, 0.0, 0.1 * expected);
  EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.1 * expected);
}

// The top corner of the box nearest the camera, found in the image as the back-projected box
// pixel that is extreme towards that corner, lies where the model puts it.
void expect_corner_found(const mjModel* m, const mjData* d, RgbdCamera& camera) {
  RgbdFrame f;
  camera.capture(d, f);
  const int box = mj_name2id(m, mjOBJ_GEOM, "box_geom");
  const Eigen::Vector3d c(d->geom_xpos + 3 * box);
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = d->geom_xmat[9 * box + i];
  const Eigen::Vector3d h(m->geom_size + 3 * box);
  // the top corner facing the camera
  const Eigen::Vector3d to_cam = R.transpose() * (f.pose.position - c);
  const Eigen::Vector3d s(to_cam.x() > 0 ? 1 : -1, to_cam.y() > 0 ? 1 : -1, 1);
  const Eigen::Vector3d corner = c + R * s.cwiseProduct(h);
  double best = -1e9;
  Eigen::Vector3d found = Eigen::Vector3d::Zero();
  for (int v = 0; v < f.intrinsics.height; ++v) {
    for (int u = 0; u < f.intrinsics.width; ++u) {
      const int i = f.index(u, v);
      if (f.geom[i] != box || f.depth[i] <= 0) continue;
      const Eigen::Vector3d p = back_project(f.intrinsics, f.pose, u, v, f.depth[i]);
      const double score = s.cwiseQuotient(h).dot(R.transpose() * (p - c));
      if (score > best) {
        best = score;
        found = p;
      }
    }
  }
  EXPECT_LT((found - corner).norm(), 0.002)
      << "found " << found.transpose() << " true " << corner.transpose();
}

TEST_F(CameraTest, BackProjectedBoxCornerIsWhereTheModelPutsIt) {
  auto m = testing::load_inline(scene_xml(1.0));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const Eigen::Vector3d box(0.25, 0.05, 0.04);
  CameraConfig c;  // D435i 640x480, centred principal point
  RgbdCamera centred(m.get(), CameraPose::look_at({0.55, -0.25, 0.45}, box), c);
  expect_corner_found(m.get(), d.get(), centred);
  // an off-centre principal point shifts the frustum; back-projection must agree
  c.intrinsics.cx = 301.25;
  c.intrinsics.cy = 252.5;
  RgbdCamera shifted(m.get(), CameraPose::look_at({0.45, 0.35, 0.5}, box), c);
  expect_corner_found(m.get(), d.get(), shifted);
  // the model camera, looking down from 0.6 m
  auto m2 = testing::load_inline(scene_xml(0.6));
  DataPtr d2(mj_makeData(m2.get()));
  mj_forward(m2.get(), d2.get());
  RgbdCamera named(m2.get(), "down", CameraConfig{});
  expect_corner_found(m2.get(), d2.get(), named);
}

TEST_F(CameraTest, ProjectInvertsBackProject) {
  const CameraIntrinsics k{640, 480, 615, 615, 300.0, 250.0};
  const CameraPose pose = CameraPose::look_at({1, 2, 3}, {0, 0, 0});
  const Eigen::Vector3d p = back_project(k, pose, 123.4, 56.7, 2.5);
  double depth = 0;
  const Eigen::Vector2d uv = project(k, pose, p, &depth);
  EXPECT_NEAR(uv.x(), 123.4, 1e-9);
  EXPECT_NEAR(uv.y(), 56.7, 1e-9);
  EXPECT_NEAR(depth, 2.5, 1e-12);
}

TEST_F(CameraTest, SegmentationGivesEachObjectItsOwnIdAndBackgroundZero) {
  auto m = testing::load_inline(scene_xml(1.2));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  RgbdCamera camera(m.get(), CameraPose::look_at({0.9, -0.9, 1.0}, {0, 0, 0}), small_config());
  RgbdFrame f;
  camera.capture(d.get(), f);
  std::map<int, int> pixels;
  for (int id : f.object) ++pixels[id];
  const std::array<const char*, 3> bodies = {"box", "ball", "can"};
  ASSERT_EQ(pixels.size(), 4u);  // background + three objects
  EXPECT_GT(pixels[0], 0);
  for (const char* name : bodies) {
    const int body = mj_name2id(m.get(), mjOBJ_BODY, name);
    EXPECT_GT(pixels[body], 20) << name;
    // the object's centre projects onto its own id and geom
    const Eigen::Vector2d uv = project(f.intrinsics, f.pose, Eigen::Vector3d(d->xpos + 3 * body));
    const int i =
        f.index(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
    EXPECT_EQ(f.object[i], body) << name;
    EXPECT_EQ(f.geom[i], m->body_geomadr[body]) << name;
  }
  // sky and floor are background; the floor geom is still identified
  EXPECT_EQ(f.object[f.index(0, 0)], 0);
  EXPECT_EQ(f.geom[f.index(80, 119)], mj_name2id(m.get(), mjOBJ_GEOM, "floor"));
}

TEST_F(CameraTest, CaptureOnlyReadsTheSimulation) {
  auto m = testing::load_inline(scene_xml(1.0));
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  // a byte copy of the whole buffer (mj_copyData skips the alignment padding between arrays)
  std::vector<unsigned char> before(static_cast<unsigned char*>(d->buffer),
                                    static_cast<unsigned char*>(d->buffer) + m->nbuffer);
  const int pstack = d->pstack;
  RgbdCamera camera(m.get(), "down", small_config());
  RgbdFrame f;
  camera.capture(d.get(), f);
  EXPECT_EQ(0, std::memcmp(before.data(), d->buffer, m->nbuffer));
  EXPECT_EQ(pstack, d->pstack);
}

TEST_F(CameraTest, UnequalFocalLengthsAreRejected) {
  auto m = testing::load_inline(scene_xml(1.0));
  CameraConfig c;
  c.intrinsics.fx = 610;
  EXPECT_THROW(RgbdCamera(m.get(), "down", c), ConfigError);
  EXPECT_THROW(RgbdCamera(m.get(), "nope", CameraConfig{}), ConfigError);
}

}  // namespace
}  // namespace rg
