#pragma once
// MuJoCo's abstract scene (mjvScene) and GPU context (mjrContext) for one image size, viewed by
// a free camera (lookat, distance, azimuth, elevation) or a named model camera. Needs a current
// GL context: an offscreen one (GlContext; the offscreen buffer is sized to the image, whatever
// the model's <visual> says) or a window's (the viewer: drawing goes to the window's buffer).

#include <mujoco/mujoco.h>

#include <array>
#include <string>

#include "sim/scene_builder.h"

namespace rg {

struct ViewSpec {
  std::string camera;                                // a model camera by name; empty: free camera
  std::array<double, 3> lookat = {0.50, 0.0, 0.80};  // [m] world
  double distance = 1.3;                             // [m] from lookat
  double azimuth = 140.0;                            // [deg] about world z (MuJoCo's convention)
  double elevation = -22.0;                          // [deg] negative looks down
};

enum class RenderTarget { kOffscreen, kWindow };

class SceneRenderer {
 public:
  // `multisamples` < 0 keeps the model's offsamples; 0 turns anti-aliasing off (needed for
  // exact segmentation colours). Text is 150 % from 600 px of height, or as `font_scale` says.
  SceneRenderer(const mjModel* m, int width, int height, int multisamples = -1,
                RenderTarget target = RenderTarget::kOffscreen, int font_scale = 0);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Throws ConfigError for an unknown camera name.
  void set_view(const ViewSpec& view);
  // Copies `d` into the renderer's own mjData and builds the scene from the copy: rendering
  // never writes the simulation's data (mjv_updateScene takes a non-const mjData).
  void update(const mjData* d);
  // Builds the scene again from the copy, seen by `camera` (a second view of the same state).
  void update_scene(mjvCamera& camera);
  // The copy the last update() built the scene from.
  const mjData* snapshot() const { return data_.get(); }

  void render();
  void render(const mjrRect& viewport);
  // Draws `left` at the top-left corner over the last render().
  void text(const std::string& left, const std::string& right = "");
  void text(const mjrRect& viewport, int grid, const std::string& left,
            const std::string& right = "");
  // Draws an RGB image (rows bottom-up) into `viewport`, which has its size.
  void draw_pixels(const unsigned char* rgb, const mjrRect& viewport);
  // Rows bottom-up (OpenGL order); rgb: 3 * width * height bytes, depth: width * height raw
  // depth-buffer values in [0, 1]. Either may be null.
  void read(unsigned char* rgb, float* depth);
  // The window's framebuffer changed size (RenderTarget::kWindow only).
  void resize(int width, int height);

  const mjModel* model() const { return m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  mjrRect full() const { return {0, 0, width_, height_}; }
  mjvScene& scene() { return scene_; }
  mjvOption& option() { return option_; }
  mjvCamera& camera() { return camera_; }

 private:
  void select_buffer();

  const mjModel* m_;
  int width_, height_;
  RenderTarget target_;
  DataPtr data_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
};

}  // namespace rg
