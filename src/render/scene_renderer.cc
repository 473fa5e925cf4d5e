#include "render/scene_renderer.h"

#include "core/error.h"

namespace rg {
namespace {

constexpr int kMaxSceneGeoms = 4000;

}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height, int multisamples,
                             RenderTarget target, int font_scale)
    : m_(m), width_(width), height_(height), target_(target), data_(mj_makeData(m)) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw ConfigError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      ": width and height must be within 16..8192 pixels");
  }
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultFreeCamera(m, &camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, kMaxSceneGeoms);
  // mjr_makeContext sizes the offscreen buffer from the model's <visual>; a shallow copy of the
  // model header with our size changes only that (it reads the model, never writes it)
  mjModel sized = *m;
  sized.vis.global.offwidth = width;
  sized.vis.global.offheight = height;
  if (multisamples >= 0) sized.vis.quality.offsamples = multisamples;
  if (font_scale <= 0) font_scale = height >= 600 ? mjFONTSCALE_150 : mjFONTSCALE_100;
  mjr_makeContext(&sized, &context_, font_scale);
  if (target == RenderTarget::kWindow) {
    // the window's own framebuffer: MuJoCo's offscreen one is left at the model's size
    mjr_setBuffer(mjFB_WINDOW, &context_);
    return;
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth != width ||
      context_.offHeight != height) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw ConfigError("OpenGL: the context cannot make a " + std::to_string(width) + "x" +
                      std::to_string(height) +
                      " offscreen framebuffer (try a smaller size or MUJOCO_GL=osmesa)");
  }
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void SceneRenderer::set_view(const ViewSpec& view) {
  if (!view.camera.empty()) {
    const int id = mj_name2id(m_, mjOBJ_CAMERA, view.camera.c_str());
    if (id < 0) {
      std::string names;
      for (int i = 0; i < m_->ncam; ++i) {
        names += std::string(names.empty() ? "" : ", ") + mj_id2name(m_, mjOBJ_CAMERA, i);
      }
      throw ConfigError("--camera " + view.camera + ": the model has no such camera (it has: " +
                        (names.empty() ? "none" : names) + ")");
    }
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
    return;
  }
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = view.lookat[i];
  camera_.distance = view.distance;
  camera_.azimuth = view.azimuth;
  camera_.elevation = view.elevation;
}

void SceneRenderer::update(const mjData* d) {
  mj_copyData(data_.get(), m_, d);
  mjv_updateScene(m_, data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
}

void SceneRenderer::update_scene(mjvCamera& camera) {
  mjv_updateScene(m_, data_.get(), &option_, nullptr, &camera, mjCAT_ALL, &scene_);
}

void SceneRenderer::select_buffer() {
  mjr_setBuffer(target_ == RenderTarget::kWindow ? mjFB_WINDOW : mjFB_OFFSCREEN, &context_);
}

void SceneRenderer::render() { render(full()); }

void SceneRenderer::render(const mjrRect& viewport) {
  select_buffer();
  mjr_render(viewport, &scene_, &context_);
}

void SceneRenderer::text(const std::string& left, const std::string& right) {
  text(full(), mjGRID_TOPLEFT, left, right);
}

void SceneRenderer::text(const mjrRect& viewport, int grid, const std::string& left,
                         const std::string& right) {
  mjr_overlay(mjFONT_NORMAL, grid, viewport, left.c_str(), right.empty() ? nullptr : right.c_str(),
              &context_);
}

void SceneRenderer::draw_pixels(const unsigned char* rgb, const mjrRect& viewport) {
  select_buffer();
  mjr_drawPixels(rgb, nullptr, viewport, &context_);
}

void SceneRenderer::read(unsigned char* rgb, float* depth) {
  select_buffer();
  mjr_readPixels(rgb, depth, full(), &context_);
}

void SceneRenderer::resize(int width, int height) {
  width_ = width;
  height_ = height;
}

}  // namespace rg
