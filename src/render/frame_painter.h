#pragma once
// One frame of a run as the videos and the viewer show it: the scene from the main camera with
// the overlays (render/overlay.h) and the time/phase line, optionally the hand close-up camera
// beside it (Layout::kSceneHand) and the ToF/phase strip chart under both. Draws into a
// SceneRenderer's buffer (offscreen for a video, the window for the viewer), from the
// renderer's copy of the state: painting never writes the simulation's data.

#include <memory>
#include <string>

#include "render/overlay.h"
#include "render/scene_renderer.h"
#include "render/strip_chart.h"

namespace rg {

enum class Layout { kScene, kSceneHand };

// "scene" | "scene+hand"; throws ConfigError naming --layout.
Layout parse_layout(const std::string& text);
const char* to_string(Layout layout);

// The palm-following camera of models/gripper.xml.
inline constexpr const char* kHandCamera = "hand";

class FramePainter {
 public:
  // Throws ConfigError when the layout needs the hand camera and the model has none.
  FramePainter(const mjModel* m, Layout layout, bool overlays, double tof_max_range,
               OverlayFill fill = {});

  // Draws `d` into the whole of `r`'s buffer; the main view is `r`'s camera().
  void paint(SceneRenderer& r, const mjData* d);

  Layout layout() const { return layout_; }
  void set_layout(Layout layout);
  Overlay* overlay() { return overlay_.get(); }  // null without overlays
  bool show_text = true;
  bool show_chart = false;  // on by default with Layout::kSceneHand
  // The main view's rectangle of the last paint (the viewer's mouse acts there).
  const mjrRect& main_view() const { return main_; }

 private:
  const mjModel* m_;
  Layout layout_;
  OverlayFill fill_;
  std::unique_ptr<Overlay> overlay_;
  OverlayState state_;
  mjvCamera hand_{};
  double tof_max_range_;
  std::unique_ptr<StripChart> chart_;
  mjrRect main_{0, 0, 0, 0};
};

}  // namespace rg
