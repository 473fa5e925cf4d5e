#pragma once
// A headless OpenGL context for MuJoCo's renderer: no display, no GPU needed.
//
// OSMesa (Mesa's software rasterizer, Debian libosmesa6-dev) is the default and is linked in.
// EGL is loaded at run time (libEGL.so.1, surfaceless Mesa platform) in builds that saw
// <EGL/egl.h>; a GPU driver's EGL then renders in hardware. Select with `--gl osmesa|egl` or the
// MUJOCO_GL environment variable (as MuJoCo's Python bindings do). MuJoCo renders into its own
// offscreen framebuffer, so the context's default framebuffer stays tiny.

#include <memory>
#include <string>

namespace rg {

enum class GlBackend { kOsmesa, kEgl };

// `flag` (a --gl value) if not empty, else $MUJOCO_GL, else osmesa. Throws ConfigError naming
// the flag or variable and the accepted values.
GlBackend select_gl_backend(const std::string& flag = "");
const char* to_string(GlBackend backend);

class GlContext {
 public:
  // Creates the context and makes it current on the calling thread; throws ConfigError with
  // the reason and the fix when no context can be made.
  explicit GlContext(GlBackend backend);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  GlBackend backend() const { return backend_; }
  void make_current();

  struct Impl;  // the backend's handles (gl_context.cc)

 private:
  GlBackend backend_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rg
