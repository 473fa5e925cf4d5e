#include "render/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/error.h"
#include "render/png_writer.h"
#include "sim/sim_backend.h"

namespace rg {
namespace {

constexpr const char* kKeys = "Space\nRight\nBackspace\nC\nL\nR K F\nT G\n- +\nH\nEsc\nmouse";
constexpr const char* kActions =
    "pause / run\none physics step (paused)\nrestart the trial\ncamera: free, front, side, "
    "hand\nlayout: scene, scene+hand\nToF rays, contacts, forces\ntext, strip chart\nslower / "
    "faster (x2)\nthis help\nquit\nleft rotate, right move, scroll zoom";

Viewer& self(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

std::string glfw_error() {
  const char* what = nullptr;
  glfwGetError(&what);
  return what ? what : "no reason given";
}

}  // namespace

Viewer::Viewer(const ViewerOptions& options, OverlayFill fill)
    : options_(options), fill_(std::move(fill)) {
  if (!(options.speed > 0 && options.speed <= 100)) {
    throw ConfigError(
        "--speed: expected a factor in (0, 100] (1 = real time, 0.1 = ten times "
        "slower)");
  }
  // Debian's GLFW 3.3 talks to X11 only (a Wayland desktop runs it through Xwayland)
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw ConfigError(
        "view: no display ($DISPLAY is not set); fix: run it in a desktop session, over ssh -X, "
        "or headless under xvfb-run");
  }
  if (!glfwInit()) {
    throw ConfigError("view: cannot open the display " + std::string(display ? display : "") +
                      " (" + glfw_error() + "); fix: check $DISPLAY, or run under xvfb-run");
  }
  glfwWindowHint(GLFW_SAMPLES, options.samples);
  window_ = glfwCreateWindow(options.width, options.height, "reflexgrasp view", nullptr, nullptr);
  if (!window_) {
    // e.g. a virtual X server without multisampled visuals
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(options.width, options.height, "reflexgrasp view", nullptr, nullptr);
  }
  if (!window_) {
    const std::string why = glfw_error();
    glfwTerminate();
    throw ConfigError("view: cannot open an OpenGL window (" + why +
                      "); fix: a display with OpenGL (Mesa: libgl1-mesa-dri), or xvfb-run");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // pacing is the viewer's own (on_step): no blocking on vertical sync
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, on_key);
  glfwSetMouseButtonCallback(window_, on_button);
  glfwSetCursorPosCallback(window_, on_cursor);
  glfwSetScrollCallback(window_, on_scroll);
  paused_ = options.start_paused;
  help_ = options.height >= 600;  // in a small window the key list would hide the scene
}

Viewer::~Viewer() {
  painter_.reset();
  renderer_.reset();  // frees MuJoCo's GL objects while the window's context is current
  if (window_) glfwDestroyWindow(window_);
  // No glfwTerminate(): it unloads Mesa's GLX driver, whose blocks LeakSanitizer then reports as
  // leaks of an unknown module (the CI's ASan run). The viewer lives until the process ends, and
  // the process's end closes the display connection.
}

void Viewer::attach(SimBackend& backend) {
  const mjModel* m = backend.model();
  if (m != model_) {
    model_ = m;
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    // 100 % text: the key list must leave the scene visible
    renderer_ =
        std::make_unique<SceneRenderer>(m, w, h, -1, RenderTarget::kWindow, mjFONTSCALE_100);
    renderer_->set_view(options_.view);
    free_camera_ = renderer_->camera();
    if (!options_.view.camera.empty()) {
      mjv_defaultFreeCamera(m, &free_camera_);
      ViewSpec v;
      for (int i = 0; i < 3; ++i) free_camera_.lookat[i] = v.lookat[i];
      free_camera_.distance = v.distance;
      free_camera_.azimuth = v.azimuth;
      free_camera_.elevation = v.elevation;
    }
    cameras_ = {""};
    for (const char* name : {"front", "side", kHandCamera}) {
      if (mj_name2id(m, mjOBJ_CAMERA, name) >= 0) cameras_.push_back(name);
    }
    if (!options_.view.camera.empty() &&
        std::find(cameras_.begin(), cameras_.end(), options_.view.camera) == cameras_.end()) {
      cameras_.push_back(options_.view.camera);
    }
    camera_ = static_cast<int>(std::find(cameras_.begin(), cameras_.end(), options_.view.camera) -
                               cameras_.begin());
    painter_ =
        std::make_unique<FramePainter>(m, options_.layout, true, options_.tof_max_range, fill_);
  }
  steps_ = 0;
  steps_asked_ = 0;
  restart_ = false;
  message_.clear();
  next_sim_frame_ = 0.0;
  reset_pacing(0.0);
  backend.set_observer(1.0 / m->opt.timestep,
                       [this](const mjModel* mm, const mjData* d) { on_step(mm, d); });
}

void Viewer::reset_pacing(double sim_time) {
  sim0_ = sim_time;
  wall0_ = Clock::now();
}

void Viewer::on_step(const mjModel*, const mjData* d) {
  ++steps_;
  if (steps_ == options_.screenshot_after) {
    paint(d);
    save_screenshot();
    glfwSwapBuffers(window_);
  }
  const Clock::time_point now = Clock::now();
  if (!options_.paced) {
    if (d->time >= next_sim_frame_) {
      paint(d);
      glfwSwapBuffers(window_);
      next_sim_frame_ = d->time + 1.0 / options_.fps;
      glfwPollEvents();
      handle_events();
    }
  } else {
    // Real time comes first: while the run is behind wall time (a frame took longer than its
    // period, as in software GL) it steps without drawing until it has caught up, so a slow
    // display lowers the frame rate, not the speed; it still draws twice a second at least.
    const auto target =
        wall0_ + std::chrono::duration_cast<Clock::duration>(
                     std::chrono::duration<double>((d->time - sim0_) / options_.speed));
    const std::chrono::duration<double> period(1.0 / options_.fps), since = now - last_paint_;
    const bool behind = now - target > period;
    if (since >= period && (!behind || since >= std::chrono::milliseconds(500))) {
      paint(d);
      glfwSwapBuffers(window_);
      glfwPollEvents();
      handle_events();
    }
    const auto late = Clock::now() - target;
    if (late < -std::chrono::milliseconds(1)) {
      std::this_thread::sleep_until(target);
    } else if (late > std::chrono::seconds(2)) {
      // the physics itself is slower than asked: run on from here rather than build a backlog
      reset_pacing(d->time);
    }
  }
  if (paused_) wait_while_paused(d);
}

void Viewer::wait_while_paused(const mjData* d) {
  while (paused_ && steps_asked_ == 0) {
    paint(d);
    glfwSwapBuffers(window_);
    glfwWaitEventsTimeout(1.0 / options_.fps);
    handle_events();
  }
  if (steps_asked_ > 0) --steps_asked_;
  reset_pacing(d->time);
}

void Viewer::handle_events() {
  if (glfwWindowShouldClose(window_)) throw Closed{};
  if (restart_) {
    restart_ = false;
    throw Restart{};
  }
}

void Viewer::paint(const mjData* d) {
  const Clock::time_point start = Clock::now();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w < 16 || h < 16) return;  // minimised
  renderer_->resize(w, h);
  painter_->paint(*renderer_, d);
  const mjrRect view = painter_->main_view();
  if (help_) {
    const mjrRect upper{0, view.bottom, w, h - view.bottom};
    renderer_->text(upper, mjGRID_TOPRIGHT, std::string(kKeys), std::string(kActions));
  }
  renderer_->text(view, mjGRID_BOTTOMLEFT, status(), message_);
  last_paint_ = Clock::now();
  paint_seconds_ += std::chrono::duration<double>(last_paint_ - start).count();
  ++frames_;
}

std::string Viewer::status() const {
  char line[160];
  const std::string& cam = cameras_.empty() ? "" : cameras_[camera_];
  std::snprintf(line, sizeof(line), "%s  %s  camera %s  step %ld  (H: keys)",
                paused_ ? "PAUSED" : "running", options_.paced ? "" : "unpaced",
                cam.empty() ? "free" : cam.c_str(), steps_);
  std::string s = line;
  if (options_.paced) {
    char speed[32];
    std::snprintf(speed, sizeof(speed), "  %gx real time", options_.speed);
    s += speed;
  }
  return s;
}

void Viewer::save_screenshot() {
  const int w = renderer_->width(), h = renderer_->height();
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(w) * h), top(rgb.size());
  renderer_->read(rgb.data(), nullptr);
  for (int v = 0; v < h; ++v) {
    std::copy_n(rgb.data() + 3 * static_cast<std::size_t>(h - 1 - v) * w, 3 * w,
                top.data() + 3 * static_cast<std::size_t>(v) * w);
  }
  write_png_rgb8(options_.screenshot, w, h, top.data());
  screenshot_taken_ = true;
}

bool Viewer::after_run(const std::string& summary) {
  if (!renderer_) return false;
  // the run's mjData is gone: the renderer's copy of the last drawn state is shown
  DataPtr last(mj_makeData(model_));
  mj_copyData(last.get(), model_, renderer_->snapshot());
  message_ = summary;
  if (options_.exit_at_end) {
    paint(last.get());
    if (!options_.screenshot.empty() && !screenshot_taken_) save_screenshot();
    glfwSwapBuffers(window_);
    return false;
  }
  message_ += "   Backspace: run again, Esc: quit";
  for (;;) {
    paint(last.get());
    glfwSwapBuffers(window_);
    glfwWaitEventsTimeout(1.0 / options_.fps);
    if (glfwWindowShouldClose(window_)) return false;
    if (restart_) {
      restart_ = false;
      paused_ = options_.start_paused;
      steps_asked_ = 0;
      return true;
    }
  }
}

void Viewer::set_camera(int index) {
  camera_ = index;
  mjvCamera& cam = renderer_->camera();
  if (cameras_[index].empty()) {
    cam = free_camera_;
    return;
  }
  if (cam.type == mjCAMERA_FREE) free_camera_ = cam;
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(model_, mjOBJ_CAMERA, cameras_[index].c_str());
}

void Viewer::on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  Viewer& v = self(w);
  if (!v.renderer_) return;
  Overlay* o = v.painter_->overlay();
  switch (key) {
    case GLFW_KEY_SPACE:
      v.paused_ = !v.paused_;
      break;
    case GLFW_KEY_RIGHT:
      if (v.paused_) ++v.steps_asked_;
      break;
    case GLFW_KEY_BACKSPACE:
      v.restart_ = true;
      break;
    case GLFW_KEY_C:
      v.set_camera(
          (v.camera_ + ((mods & GLFW_MOD_SHIFT) ? -1 : 1) + static_cast<int>(v.cameras_.size())) %
          static_cast<int>(v.cameras_.size()));
      break;
    case GLFW_KEY_L:
      if (mj_name2id(v.model_, mjOBJ_CAMERA, kHandCamera) >= 0) {
        v.painter_->set_layout(v.painter_->layout() == Layout::kScene ? Layout::kSceneHand
                                                                      : Layout::kScene);
      }
      break;
    case GLFW_KEY_R:
      o->rays = !o->rays;
      break;
    case GLFW_KEY_K:
      o->contacts = !o->contacts;
      break;
    case GLFW_KEY_F:
      o->forces = !o->forces;
      break;
    case GLFW_KEY_T:
      v.painter_->show_text = !v.painter_->show_text;
      break;
    case GLFW_KEY_G:
      v.painter_->show_chart = !v.painter_->show_chart;
      break;
    case GLFW_KEY_H:
    case GLFW_KEY_F1:
      v.help_ = !v.help_;
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
      v.options_.speed = std::fmax(v.options_.speed / 2, 1.0 / 64);
      v.reset_pacing(v.renderer_->snapshot()->time);
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
      v.options_.speed = std::fmin(v.options_.speed * 2, 4.0);
      v.reset_pacing(v.renderer_->snapshot()->time);
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(w, GLFW_TRUE);
      break;
    default:
      break;
  }
}

void Viewer::on_button(GLFWwindow* w, int, int, int) {
  Viewer& v = self(w);
  v.left_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v.middle_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  v.right_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(w, &v.last_x_, &v.last_y_);
}

// as MuJoCo's simulate: left drag rotates, right drag moves, middle drag zooms (shift: in the
// horizontal plane); a drag with a model camera selected takes the free camera over
void Viewer::on_cursor(GLFWwindow* w, double x, double y) {
  Viewer& v = self(w);
  if (!v.renderer_ || (!v.left_ && !v.middle_ && !v.right_)) return;
  const double dx = x - v.last_x_, dy = y - v.last_y_;
  v.last_x_ = x;
  v.last_y_ = y;
  if (!v.cameras_[v.camera_].empty()) v.set_camera(0);
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  mjtMouse action = mjMOUSE_ZOOM;
  if (v.right_) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (v.left_) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  }
  mjv_moveCamera(v.model_, action, dx / height, dy / height, &v.renderer_->scene(),
                 &v.renderer_->camera());
}

void Viewer::on_scroll(GLFWwindow* w, double, double dy) {
  Viewer& v = self(w);
  if (!v.renderer_) return;
  if (!v.cameras_[v.camera_].empty()) v.set_camera(0);
  mjv_moveCamera(v.model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &v.renderer_->scene(),
                 &v.renderer_->camera());
}

}  // namespace rg
