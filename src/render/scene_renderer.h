#pragma once
// MuJoCo's abstract scene (mjvScene) and GPU context (mjrContext) for one image size, viewed by
// a free camera (lookat, distance, azimuth, elevation) or a named model camera. Needs a current
// GlContext. The offscreen buffer is sized to the image, whatever the model's <visual> says.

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

class SceneRenderer {
 public:
  // `multisamples` < 0 keeps the model's offsamples; 0 turns anti-aliasing off (needed for
  // exact segmentation colours).
  SceneRenderer(const mjModel* m, int width, int height, int multisamples = -1);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Throws ConfigError for an unknown camera name.
  void set_view(const ViewSpec& view);
  // Copies `d` into the renderer's own mjData and builds the scene from the copy: rendering
  // never writes the simulation's data (mjv_updateScene takes a non-const mjData).
  void update(const mjData* d);
  // The copy the last update() built the scene from.
  const mjData* snapshot() const { return data_.get(); }

  void render();
  // Draws `left` at the top-left corner over the last render().
  void text(const std::string& left, const std::string& right = "");
  // Rows bottom-up (OpenGL order); rgb: 3 * width * height bytes, depth: width * height raw
  // depth-buffer values in [0, 1]. Either may be null.
  void read(unsigned char* rgb, float* depth);

  const mjModel* model() const { return m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  mjvScene& scene() { return scene_; }
  mjvOption& option() { return option_; }
  mjvCamera& camera() { return camera_; }

 private:
  const mjModel* m_;
  int width_, height_;
  DataPtr data_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
};

}  // namespace rg
