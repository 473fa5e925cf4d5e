#include "render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "core/error.h"

#if __has_include(<EGL/egl.h>) && __has_include(<EGL/eglext.h>)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#define RG_HAVE_EGL 1
#else
#define RG_HAVE_EGL 0
#endif

namespace rg {
namespace {

// MuJoCo draws into its own framebuffer object; the window-system buffer only has to exist
constexpr int kDefaultBufferSize = 16;

GlBackend parse_backend(const std::string& value, const std::string& origin) {
  if (value == "osmesa") return GlBackend::kOsmesa;
  if (value == "egl") return GlBackend::kEgl;
  throw ConfigError(origin + ": unknown OpenGL backend '" + value +
                    "' (expected osmesa|egl; osmesa works on any machine)");
}

}  // namespace

GlBackend select_gl_backend(const std::string& flag) {
  if (!flag.empty()) return parse_backend(flag, "--gl");
  const char* env = std::getenv("MUJOCO_GL");
  if (env && *env) return parse_backend(env, "MUJOCO_GL");
  return GlBackend::kOsmesa;
}

const char* to_string(GlBackend backend) { return backend == GlBackend::kEgl ? "egl" : "osmesa"; }

struct GlContext::Impl {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> buffer;
#if RG_HAVE_EGL
  // EGL is resolved at run time so that an OSMesa process never loads libEGL (MuJoCo's GL
  // loader picks the first GL library it finds loaded)
  void* lib = nullptr;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  decltype(&eglMakeCurrent) make_current = nullptr;
  decltype(&eglDestroyContext) destroy_context = nullptr;
  decltype(&eglTerminate) terminate = nullptr;
#endif
};

namespace {

#if RG_HAVE_EGL
void create_egl(GlContext::Impl& impl) {
  auto fail = [](const std::string& why) {
    throw ConfigError("OpenGL backend egl: " + why +
                      " (use MUJOCO_GL=osmesa or --gl osmesa for software rendering)");
  };
  impl.lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
  if (!impl.lib) fail("cannot load libEGL.so.1");
  auto sym = [&](const char* name) {
    void* p = dlsym(impl.lib, name);
    if (!p) fail(std::string("libEGL.so.1 lacks ") + name);
    return p;
  };
  auto get_proc = reinterpret_cast<decltype(&eglGetProcAddress)>(sym("eglGetProcAddress"));
  auto initialize = reinterpret_cast<decltype(&eglInitialize)>(sym("eglInitialize"));
  auto choose_config = reinterpret_cast<decltype(&eglChooseConfig)>(sym("eglChooseConfig"));
  auto bind_api = reinterpret_cast<decltype(&eglBindAPI)>(sym("eglBindAPI"));
  auto create_context = reinterpret_cast<decltype(&eglCreateContext)>(sym("eglCreateContext"));
  impl.make_current = reinterpret_cast<decltype(&eglMakeCurrent)>(sym("eglMakeCurrent"));
  impl.destroy_context = reinterpret_cast<decltype(&eglDestroyContext)>(sym("eglDestroyContext"));
  impl.terminate = reinterpret_cast<decltype(&eglTerminate)>(sym("eglTerminate"));

  // surfaceless needs no X server or DRM device; fall back to the default display
  auto platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
  if (platform_display) {
    impl.display = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (impl.display == EGL_NO_DISPLAY) {
    auto get_display = reinterpret_cast<decltype(&eglGetDisplay)>(sym("eglGetDisplay"));
    impl.display = get_display(EGL_DEFAULT_DISPLAY);
  }
  if (impl.display == EGL_NO_DISPLAY) fail("no EGL display");
  EGLint major = 0, minor = 0;
  if (initialize(impl.display, &major, &minor) != EGL_TRUE) fail("eglInitialize failed");
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_COLOR_BUFFER_TYPE,
                               EGL_RGB_BUFFER,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (choose_config(impl.display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    fail("no EGL config with 8-bit RGBA and a 24-bit depth buffer");
  }
  if (bind_api(EGL_OPENGL_API) != EGL_TRUE) fail("cannot bind the desktop OpenGL API");
  impl.context = create_context(impl.display, config, EGL_NO_CONTEXT, nullptr);
  if (impl.context == EGL_NO_CONTEXT) fail("eglCreateContext failed");
  if (impl.make_current(impl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl.context) != EGL_TRUE) {
    fail("eglMakeCurrent failed");
  }
}
#endif

void create_osmesa(GlContext::Impl& impl) {
  impl.osmesa = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (!impl.osmesa) {
    throw ConfigError(
        "OpenGL backend osmesa: OSMesaCreateContextExt failed (install Debian's libosmesa6, "
        "scripts/install-deps.sh)");
  }
  impl.buffer.assign(4 * kDefaultBufferSize * kDefaultBufferSize, 0);
}

}  // namespace

GlContext::GlContext(GlBackend backend) : backend_(backend), impl_(std::make_unique<Impl>()) {
  if (backend == GlBackend::kEgl) {
#if RG_HAVE_EGL
    create_egl(*impl_);
#else
    throw ConfigError(
        "OpenGL backend egl: this build has no EGL support (build with Debian's libegl-dev "
        "installed, or use MUJOCO_GL=osmesa)");
#endif
  } else {
    create_osmesa(*impl_);
  }
  make_current();
}

GlContext::~GlContext() {
  if (impl_->osmesa) OSMesaDestroyContext(impl_->osmesa);
#if RG_HAVE_EGL
  if (impl_->context != EGL_NO_CONTEXT) {
    impl_->make_current(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    impl_->destroy_context(impl_->display, impl_->context);
  }
  if (impl_->display != EGL_NO_DISPLAY) impl_->terminate(impl_->display);
    // libEGL stays loaded: MuJoCo's GL loader may still hold function pointers into it
#endif
}

void GlContext::make_current() {
  if (impl_->osmesa) {
    if (!OSMesaMakeCurrent(impl_->osmesa, impl_->buffer.data(), GL_UNSIGNED_BYTE,
                           kDefaultBufferSize, kDefaultBufferSize)) {
      throw ConfigError("OpenGL backend osmesa: OSMesaMakeCurrent failed");
    }
    return;
  }
#if RG_HAVE_EGL
  if (impl_->make_current(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context) !=
      EGL_TRUE) {
    throw ConfigError("OpenGL backend egl: eglMakeCurrent failed");
  }
#endif
}

}  // namespace rg
