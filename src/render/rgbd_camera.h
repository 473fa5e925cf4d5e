#pragma once
// A simulated RGB-D camera: colour, metric depth and per-pixel segmentation of the MuJoCo scene,
// with the Intel RealSense D435i colour stream's intrinsics by default (640x480, ~69 x 42 deg).
//
// Conventions (OpenCV's): pixel (u, v) with u to the right and v down, pixel centres at integer
// coordinates; camera frame x right, y down, z along the optical axis. Depth is the distance
// along z [m], 0 where the camera gets no return. Rows are stored top row first.
//
// MuJoCo 2.2.2 cameras have a single fovy and square pixels, so fx must equal fy; the principal
// point (cx, cy) may be anywhere: the GL frustum is shifted to match it exactly. Needs a current
// GlContext. capture() only reads the simulation's mjData.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "render/scene_renderer.h"

namespace rg {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 615.0;  // [px] focal length (D435i colour, 640x480)
  double fy = 615.0;  // [px]; must equal fx (see above)
  double cx = 319.5;  // [px] principal point; (width - 1) / 2 is the image centre
  double cy = 239.5;  // [px]
};

// Vertical field of view [deg] that gives focal length fy at this image height.
double fovy_deg(const CameraIntrinsics& k);

// Stereo depth error grows with the square of the distance: sigma = base + quadratic * z^2,
// Gaussian per pixel, seeded. d435i(): ~2.5 mm at 1 m (0.08 px subpixel disparity error,
// 50 mm baseline, ~615 px focal length).
struct DepthNoise {
  double base = 0.0;       // [m]
  double quadratic = 0.0;  // [1/m]
  static DepthNoise d435i() { return {0.0, 0.0026}; }
};

struct CameraConfig {
  CameraIntrinsics intrinsics;
  DepthNoise noise;          // zero: exact depth
  double min_depth = 0.0;    // [m] nearer returns read 0 (D435i: ~0.28 m)
  double max_depth = 10.0;   // [m] farther returns read 0
  std::uint64_t seed = 1;    // depth noise
  bool segmentation = true;  // a second render pass for the id images
};

struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] world
  // columns: the camera's x (right), y (down), z (optical axis) in world coordinates
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // Looking from `eye` at `target` with the image's up towards `up`.
  static CameraPose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                            const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
};

struct RgbdFrame {
  double time = 0.0;  // [s] simulated time of the rendered state
  CameraIntrinsics intrinsics;
  CameraPose pose;
  std::vector<std::uint8_t> rgb;     // 3 bytes per pixel
  std::vector<float> depth;          // [m] along the optical axis; 0 = no return
  std::vector<std::int32_t> geom;    // model geom id seen at the pixel; -1 = none (sky)
  std::vector<std::int32_t> object;  // the geom's root body (m->body_rootid): every free object
                                     // and the robot get their own id; world geoms and sky: 0
  int index(int u, int v) const { return v * intrinsics.width + u; }
};

class RgbdCamera {
 public:
  // Pose from the model camera `name` (followed when it moves with a body), projection from
  // `config.intrinsics`. Throws ConfigError for an unknown camera or fx != fy.
  RgbdCamera(const mjModel* m, const std::string& name, const CameraConfig& config);
  // A camera fixed in the world at `pose`.
  RgbdCamera(const mjModel* m, const CameraPose& pose, const CameraConfig& config);

  // Renders `d`; `frame`'s buffers are reused across calls.
  void capture(const mjData* d, RgbdFrame& frame);
  const CameraConfig& config() const { return config_; }

 private:
  void set_projection(const CameraPose& pose);
  // the stages of capture: colour and metric depth, then (config.segmentation) the geom and
  // object of each pixel; n pixels
  void read_color_depth(std::size_t n, RgbdFrame& frame);
  void read_segmentation(std::size_t n, RgbdFrame& frame);

  const mjModel* m_;
  CameraConfig config_;
  int camera_id_ = -1;  // model camera, or -1 for the fixed pose_
  CameraPose pose_;
  SceneRenderer renderer_;
  std::mt19937_64 rng_;
  std::vector<unsigned char> rgb_gl_, seg_gl_;  // bottom-up, as read from GL
  std::vector<float> depth_gl_;
};

// The world point seen at pixel (u, v) with depth `depth` [m] along the optical axis.
Eigen::Vector3d back_project(const CameraIntrinsics& k, const CameraPose& pose, double u, double v,
                             double depth);
// Pixel (u, v) of a world point; `depth` receives its distance along the optical axis.
Eigen::Vector2d project(const CameraIntrinsics& k, const CameraPose& pose,
                        const Eigen::Vector3d& world, double* depth = nullptr);

}  // namespace rg
