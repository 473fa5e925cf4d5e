#pragma once
// The live viewer: a GLFW window that shows a simulated run as it is simulated. It is a
// SimBackend observer called after every physics step, so it never changes the run: it paces
// the simulation to wall time (or slower) by sleeping in the observer, and pauses by not
// returning from it. Keys (listed in the window) pause, single-step, restart, switch cameras
// and toggle the overlays; the mouse moves the free camera as in MuJoCo's `simulate`.
//
// Restart and close are exceptions thrown from the observer, out of the run: the caller runs
// the trial again from its start, or stops.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "render/frame_painter.h"
#include "render/scene_renderer.h"

struct GLFWwindow;

namespace rg {

class SimBackend;

struct ViewerOptions {
  int width = 1280, height = 720;
  double speed = 1.0;  // simulated seconds per wall second (0.1: ten times slower)
  bool paced = true;   // false: as fast as it renders, a frame every 1/fps simulated seconds
  double fps = 60.0;
  long screenshot_after = -1;  // physics steps; -1: none
  std::string screenshot;      // the PNG to write then
  bool exit_at_end = false;    // close when the trial ends instead of showing its last state
  bool start_paused = false;
  int samples = 4;  // the window's multisampling (0: no anti-aliasing, faster in software GL)
  ViewSpec view;
  Layout layout = Layout::kScene;
  double tof_max_range = 0.2;
};

class Viewer {
 public:
  struct Restart {};  // thrown from the observer: the user asked to run the trial again
  struct Closed {};   // thrown from the observer: the window was closed

  // Opens the window. Throws ConfigError (one line, with the fix) when there is no display.
  Viewer(const ViewerOptions& options, OverlayFill fill = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Before each run: the renderer for the backend's model, the observer on every physics step.
  void attach(SimBackend& backend);
  // After a run: shows its last drawn state and `summary` until the window is closed (false)
  // or the user restarts (true). With exit_at_end: draws once and returns false.
  bool after_run(const std::string& summary);

  int frames() const { return frames_; }
  double paint_seconds() const { return paint_seconds_; }  // wall time spent drawing
  bool screenshot_taken() const { return screenshot_taken_; }

 private:
  void on_step(const mjModel* m, const mjData* d);
  void paint(const mjData* d);
  void save_screenshot();
  void handle_events();  // acts on the keys pressed since the last call; may throw
  void wait_while_paused(const mjData* d);
  void reset_pacing(double sim_time);
  void set_camera(int index);
  std::string status() const;

  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);

  using Clock = std::chrono::steady_clock;
  ViewerOptions options_;
  OverlayFill fill_;
  GLFWwindow* window_ = nullptr;
  const mjModel* model_ = nullptr;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<FramePainter> painter_;
  std::vector<std::string> cameras_;  // "" (free) and the model's front, side, hand
  int camera_ = 0;
  mjvCamera free_camera_{};
  // state of the run
  long steps_ = 0;
  bool paused_ = false, restart_ = false, help_ = true;
  int steps_asked_ = 0;  // Right presses not yet stepped (several may come in one wait)
  double next_sim_frame_ = 0.0, sim0_ = 0.0;
  Clock::time_point wall0_, last_paint_;
  std::string message_;
  // mouse
  bool left_ = false, middle_ = false, right_ = false;
  double last_x_ = 0, last_y_ = 0;
  // measurements
  int frames_ = 0;
  double paint_seconds_ = 0.0;
  bool screenshot_taken_ = false;
};

}  // namespace rg
