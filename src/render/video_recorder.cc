#include "render/video_recorder.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/output_path.h"
#include "render/png_writer.h"
#include "sim/sim_backend.h"

namespace rg {
namespace {

void check_options(const VideoOptions& o) {
  if (o.out.empty()) throw ConfigError("--out: the video file to write is required");
  if (!(o.slowmo > 0 && o.slowmo <= 1000)) {
    throw ConfigError("--slowmo " + short_number(o.slowmo) +
                      ": expected a factor in (0, 1000] (1 = real time, 10 = ten times slower)");
  }
  if (!(o.view.distance > 0)) throw ConfigError("--distance: expected a positive distance [m]");
  if (o.multisamples < -1 || o.multisamples > 16) {
    throw ConfigError("--samples: expected 0..16 anti-aliasing samples");
  }
  // before the run: a path that cannot be written is refused before anything is
  check_output_file(o.out, "--out");
  if (!o.frames_dir.empty()) check_output_dir(o.frames_dir, "--frames");
}

// The free camera's pose as MuJoCo's mjv_updateCamera computes it.
CameraPose free_camera_pose(const ViewSpec& v) {
  const double az = v.azimuth * M_PI / 180, el = v.elevation * M_PI / 180;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                           std::cos(el));
  CameraPose p;
  p.position = Eigen::Vector3d(v.lookat.data()) - v.distance * forward;
  p.rotation.col(0) = forward.cross(up);
  p.rotation.col(1) = -up;
  p.rotation.col(2) = forward;
  return p;
}

// A stable, distinct colour per object id for viewing segmentation PNGs (0 stays black).
void id_colour(std::int32_t id, std::uint8_t* rgb) {
  if (id <= 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
    return;
  }
  std::uint32_t h = static_cast<std::uint32_t>(id) * 2654435761u;
  for (int i = 0; i < 3; ++i, h >>= 8) rgb[i] = static_cast<std::uint8_t>(64 + (h & 0xff) * 3 / 4);
}

}  // namespace

VideoRecorder::VideoRecorder(const VideoOptions& options, OverlayFill fill)
    : options_((check_options(options), options)),
      fill_(std::move(fill)),
      gl_(select_gl_backend(options.gl)) {}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::attach(SimBackend& backend) {
  start(backend.model());
  backend.set_observer(sample_hz(), [this](const mjModel* m, const mjData* d) { frame(m, d); });
}

void VideoRecorder::start(const mjModel* m) {
  gl_.make_current();
  renderer_ =
      std::make_unique<SceneRenderer>(m, options_.width, options_.height, options_.multisamples);
  renderer_->set_view(options_.view);
  painter_ = std::make_unique<FramePainter>(m, options_.layout, options_.overlays,
                                            options_.tof_max_range, fill_);
  rgb_.resize(3 * static_cast<std::size_t>(options_.width) * options_.height);
  if (!options_.frames_dir.empty()) {
    std::filesystem::create_directories(options_.frames_dir);
    CameraConfig config;
    CameraIntrinsics& k = config.intrinsics;
    k.width = options_.width;
    k.height = options_.height;
    k.cx = 0.5 * (k.width - 1);
    k.cy = 0.5 * (k.height - 1);
    if (options_.view.camera.empty()) {
      k.fx = k.fy = 0.5 * k.height / std::tan(0.5 * m->vis.global.fovy * M_PI / 180);
      camera_ = std::make_unique<RgbdCamera>(m, free_camera_pose(options_.view), config);
    } else {
      const int id = renderer_->camera().fixedcamid;
      k.fx = k.fy = 0.5 * k.height / std::tan(0.5 * m->cam_fovy[id] * M_PI / 180);
      camera_ = std::make_unique<RgbdCamera>(m, options_.view.camera, config);
    }
  }
  writer_ =
      std::make_unique<VideoWriter>(options_.out, options_.width, options_.height, options_.fps);
}

void VideoRecorder::frame(const mjModel* m, const mjData* d) {
  if (!renderer_) start(m);
  painter_->paint(*renderer_, d);
  renderer_->read(rgb_.data(), nullptr);
  writer_->write(rgb_.data());
  if (camera_) save_pngs(d);
}

void VideoRecorder::save_pngs(const mjData* d) {
  const int w = options_.width, h = options_.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  camera_->capture(d, rgbd_);
  png_rgb_.resize(3 * n);
  png_depth_.resize(n);
  // the colour PNG is the video frame (with overlays), top row first
  for (int v = 0; v < h; ++v) {
    std::copy_n(rgb_.data() + 3 * static_cast<std::size_t>(h - 1 - v) * w, 3 * w,
                png_rgb_.data() + 3 * static_cast<std::size_t>(v) * w);
  }
  char name[64];
  const std::filesystem::path dir(options_.frames_dir);
  std::snprintf(name, sizeof(name), "frame_%06d_color.png", png_index_);
  write_png_rgb8((dir / name).string(), w, h, png_rgb_.data());
  for (std::size_t i = 0; i < n; ++i) {
    png_depth_[i] =
        static_cast<std::uint16_t>(std::lround(std::fmin(rgbd_.depth[i] * 1e3, 65535.0)));
  }
  std::snprintf(name, sizeof(name), "frame_%06d_depth.png", png_index_);
  write_png_gray16((dir / name).string(), w, h, png_depth_.data());
  for (std::size_t i = 0; i < n; ++i) id_colour(rgbd_.object[i], png_rgb_.data() + 3 * i);
  std::snprintf(name, sizeof(name), "frame_%06d_seg.png", png_index_);
  write_png_rgb8((dir / name).string(), w, h, png_rgb_.data());
  ++png_index_;
}

void VideoRecorder::finish() {
  if (writer_) writer_->close();
}

}  // namespace rg
