#include "render/rgbd_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rg {
namespace {

void check_intrinsics(const CameraIntrinsics& k, const std::string& origin) {
  if (k.width < 16 || k.height < 16) {
    throw ConfigError(origin + ": camera image " + std::to_string(k.width) + "x" +
                      std::to_string(k.height) + " is too small (at least 16x16)");
  }
  if (!(k.fx > 0 && k.fy > 0)) throw ConfigError(origin + ": camera fx and fy must be > 0");
  // one fovy and square pixels are all a MuJoCo 2.2.2 camera can render
  if (std::fabs(k.fx - k.fy) > 1e-9 * k.fy) {
    throw ConfigError(origin + ": camera fx (" + std::to_string(k.fx) + ") != fy (" +
                      std::to_string(k.fy) +
                      "): MuJoCo 2.2.2 renders square pixels only; set fx = fy");
  }
}

// MuJoCo camera frame (x right, y up, looking along -z) -> ours (x right, y down, z forward)
CameraPose pose_from_mujoco(const mjtNum* pos, const mjtNum* xmat) {
  CameraPose p;
  p.position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = xmat[3 * i + j];
  }
  p.rotation.col(0) = r.col(0);
  p.rotation.col(1) = -r.col(1);
  p.rotation.col(2) = -r.col(2);
  return p;
}

}  // namespace

double fovy_deg(const CameraIntrinsics& k) {
  return 2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / M_PI;
}

CameraPose CameraPose::look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                               const Eigen::Vector3d& up) {
  CameraPose p;
  p.position = eye;
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  // looking along `up`: any right vector will do
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitX());
  x.normalize();
  p.rotation.col(0) = x;
  p.rotation.col(1) = z.cross(x);
  p.rotation.col(2) = z;
  return p;
}

RgbdCamera::RgbdCamera(const mjModel* m, const std::string& name, const CameraConfig& config)
    : m_(m),
      config_(config),
      renderer_(m, config.intrinsics.width, config.intrinsics.height, 0),
      rng_(config.seed) {
  check_intrinsics(config.intrinsics, "camera " + name);
  ViewSpec view;
  view.camera = name;
  renderer_.set_view(view);
  camera_id_ = renderer_.camera().fixedcamid;
}

RgbdCamera::RgbdCamera(const mjModel* m, const CameraPose& pose, const CameraConfig& config)
    : m_(m),
      config_(config),
      pose_(pose),
      renderer_(m, config.intrinsics.width, config.intrinsics.height, 0),
      rng_(config.seed) {
  check_intrinsics(config.intrinsics, "camera pose");
  // a free camera at the same eye and forward direction puts MuJoCo's headlight in the right
  // place; the exact orientation (roll) is set on the GL camera in set_projection()
  const Eigen::Vector3d f = pose.rotation.col(2);
  ViewSpec view;
  for (int i = 0; i < 3; ++i) view.lookat[i] = pose.position[i] + f[i];
  view.distance = 1.0;
  view.azimuth = std::atan2(f.y(), f.x()) * 180.0 / M_PI;
  view.elevation = std::asin(std::clamp(f.z(), -1.0, 1.0)) * 180.0 / M_PI;
  renderer_.set_view(view);
}

void RgbdCamera::set_projection(const CameraPose& pose) {
  const CameraIntrinsics& k = config_.intrinsics;
  mjvScene& scn = renderer_.scene();
  for (mjvGLCamera& cam : scn.camera) {
    for (int i = 0; i < 3; ++i) {
      cam.pos[i] = static_cast<float>(pose.position[i]);
      cam.forward[i] = static_cast<float>(pose.rotation(i, 2));
      cam.up[i] = static_cast<float>(-pose.rotation(i, 1));
    }
    // glFrustum from the intrinsics: the frustum's extent at the near plane n is (size / f) n,
    // shifted so that the optical axis lands on (cx, cy); mjr_render derives left/right from
    // the viewport's aspect ratio and frustum_center
    const double n = cam.frustum_near;
    const double mid_v = (k.cy - 0.5 * (k.height - 1)) * n / k.fy;
    cam.frustum_center = static_cast<float>((0.5 * (k.width - 1) - k.cx) * n / k.fx);
    cam.frustum_bottom = static_cast<float>(mid_v - 0.5 * k.height * n / k.fy);
    cam.frustum_top = static_cast<float>(mid_v + 0.5 * k.height * n / k.fy);
  }
}

void RgbdCamera::capture(const mjData* d, RgbdFrame& frame) {
  const CameraIntrinsics& k = config_.intrinsics;
  const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
  renderer_.update(d);
  const mjData* snap = renderer_.snapshot();
  const CameraPose pose = camera_id_ >= 0 ? pose_from_mujoco(snap->cam_xpos + 3 * camera_id_,
                                                             snap->cam_xmat + 9 * camera_id_)
                                          : pose_;
  set_projection(pose);
  frame.time = snap->time;
  frame.intrinsics = k;
  frame.pose = pose;
  read_color_depth(n, frame);
  if (!config_.segmentation) {
    frame.geom.clear();
    frame.object.clear();
    return;
  }
  read_segmentation(n, frame);
}

void RgbdCamera::read_color_depth(std::size_t n, RgbdFrame& frame) {
  const CameraIntrinsics& k = config_.intrinsics;
  rgb_gl_.resize(3 * n);
  depth_gl_.resize(n);
  frame.rgb.resize(3 * n);
  frame.depth.resize(n);
  mjvScene& scn = renderer_.scene();
  scn.flags[mjRND_SEGMENT] = 0;
  scn.flags[mjRND_IDCOLOR] = 0;
  renderer_.render();
  renderer_.read(rgb_gl_.data(), depth_gl_.data());

  // metric depth from the depth buffer (MuJoCo 2.2.2: standard, not reversed, z); OpenGL's
  // rows run bottom up
  const double near = scn.camera[0].frustum_near, far = scn.camera[0].frustum_far;
  const bool noisy = config_.noise.base > 0 || config_.noise.quadratic > 0;
  std::normal_distribution<double> unit(0.0, 1.0);
  for (int v = 0; v < k.height; ++v) {
    const std::size_t src_row = static_cast<std::size_t>(k.height - 1 - v) * k.width;
    const std::size_t dst_row = static_cast<std::size_t>(v) * k.width;
    std::copy_n(rgb_gl_.data() + 3 * src_row, 3 * k.width, frame.rgb.data() + 3 * dst_row);
    for (int u = 0; u < k.width; ++u) {
      const double z = depth_gl_[src_row + u];
      double depth = z >= 1.0 ? 0.0 : near / (1.0 - z * (1.0 - near / far));
      if (depth > 0 && noisy) {
        depth += (config_.noise.base + config_.noise.quadratic * depth * depth) * unit(rng_);
      }
      if (depth < config_.min_depth || depth > config_.max_depth) depth = 0.0;
      frame.depth[dst_row + u] = static_cast<float>(depth);
    }
  }
}

void RgbdCamera::read_segmentation(std::size_t n, RgbdFrame& frame) {
  // each scene geom drawn flat in colour (segid + 1) as 24-bit little-endian RGB
  const CameraIntrinsics& k = config_.intrinsics;
  frame.geom.resize(n);
  frame.object.resize(n);
  seg_gl_.resize(3 * n);
  mjvScene& scn = renderer_.scene();
  scn.flags[mjRND_SEGMENT] = 1;
  scn.flags[mjRND_IDCOLOR] = 1;
  renderer_.render();
  renderer_.read(seg_gl_.data(), nullptr);
  scn.flags[mjRND_SEGMENT] = 0;
  scn.flags[mjRND_IDCOLOR] = 0;
  for (int v = 0; v < k.height; ++v) {
    const std::size_t src_row = static_cast<std::size_t>(k.height - 1 - v) * k.width;
    const std::size_t dst_row = static_cast<std::size_t>(v) * k.width;
    for (int u = 0; u < k.width; ++u) {
      const unsigned char* c = seg_gl_.data() + 3 * (src_row + u);
      const int segid = (c[0] | (c[1] << 8) | (c[2] << 16)) - 1;
      int geom = -1;
      if (segid >= 0 && segid < scn.ngeom && scn.geoms[segid].objtype == mjOBJ_GEOM) {
        geom = scn.geoms[segid].objid;
      }
      frame.geom[dst_row + u] = geom;
      frame.object[dst_row + u] = geom >= 0 ? m_->body_rootid[m_->geom_bodyid[geom]] : 0;
    }
  }
}

Eigen::Vector3d back_project(const CameraIntrinsics& k, const CameraPose& pose, double u, double v,
                             double depth) {
  const Eigen::Vector3d p((u - k.cx) * depth / k.fx, (v - k.cy) * depth / k.fy, depth);
  return pose.position + pose.rotation * p;
}

Eigen::Vector2d project(const CameraIntrinsics& k, const CameraPose& pose,
                        const Eigen::Vector3d& world, double* depth) {
  const Eigen::Vector3d p = pose.rotation.transpose() * (world - pose.position);
  if (depth) *depth = p.z();
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

}  // namespace rg
