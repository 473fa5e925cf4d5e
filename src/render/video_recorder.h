#pragma once
// Records a simulated run as an H.264 MP4 (and optionally PNG frames) without touching it: a
// SimBackend observer hands each frame's state to the renderer, which draws from its own copy.
// Frames are taken every 1 / (fps * slowmo) s of simulated time, so the video plays the run
// `slowmo` times slower than real time.

#include <memory>
#include <string>
#include <vector>

#include "render/frame_painter.h"
#include "render/gl_context.h"
#include "render/overlay.h"
#include "render/rgbd_camera.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace rg {

class SimBackend;

struct VideoOptions {
  std::string out;  // the .mp4 to write
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double slowmo = 1.0;     // K: one simulated second lasts K seconds of video
  ViewSpec view;           // a named model camera or the free camera
  std::string frames_dir;  // if set: per frame colour, depth (16-bit mm) and segmentation PNGs
  std::string gl;          // --gl value; empty: $MUJOCO_GL, else osmesa
  int multisamples = -1;   // anti-aliasing samples; -1: the model's (4); 0 is ~2x faster
  bool overlays = true;
  Layout layout = Layout::kScene;  // kSceneHand: the hand close-up beside, the strip chart under
  double tof_max_range = 0.2;      // [m] drawn length of a ray that sees nothing
};

class VideoRecorder {
 public:
  // Checks the options and makes the GL context (ConfigError with the fix on failure), so a bad
  // set-up fails before the run starts.
  explicit VideoRecorder(const VideoOptions& options, OverlayFill fill = {});
  ~VideoRecorder();

  double sample_hz() const { return options_.fps * options_.slowmo; }
  // Builds the renderer for the backend's model and registers the frame observer.
  void attach(SimBackend& backend);
  // Renders one frame of `d` (called by the observer; public for direct use).
  void frame(const mjModel* m, const mjData* d);
  // Finishes the MP4; throws std::runtime_error if the encoder failed.
  void finish();
  int frames() const { return writer_ ? writer_->frames() : 0; }

 private:
  void start(const mjModel* m);
  void save_pngs(const mjData* d);

  VideoOptions options_;
  OverlayFill fill_;
  GlContext gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<FramePainter> painter_;
  std::unique_ptr<VideoWriter> writer_;
  std::unique_ptr<RgbdCamera> camera_;  // depth and segmentation for --frames
  RgbdFrame rgbd_;
  std::vector<unsigned char> rgb_;
  std::vector<std::uint8_t> png_rgb_;
  std::vector<std::uint16_t> png_depth_;
  int png_index_ = 0;
};

}  // namespace rg
