#include "render/frame_painter.h"

#include <algorithm>

#include "core/error.h"

namespace rg {
namespace {

constexpr double kChartWindow = 5.0;  // [s] of readings in the strip chart

}  // namespace

Layout parse_layout(const std::string& text) {
  if (text == "scene") return Layout::kScene;
  if (text == "scene+hand") return Layout::kSceneHand;
  throw ConfigError("--layout " + printable(text) +
                    ": expected scene (one camera) or scene+hand (the scene, the hand close-up "
                    "and the ToF/phase strip chart)");
}

const char* to_string(Layout layout) {
  return layout == Layout::kSceneHand ? "scene+hand" : "scene";
}

FramePainter::FramePainter(const mjModel* m, Layout layout, bool overlays, double tof_max_range,
                           OverlayFill fill)
    : m_(m), layout_(layout), fill_(std::move(fill)), tof_max_range_(tof_max_range) {
  // the chart needs the readings even when nothing is drawn over the scene
  overlay_ = std::make_unique<Overlay>(m, tof_max_range);
  if (!overlays) overlay_->rays = overlay_->contacts = overlay_->forces = false;
  show_text = overlays;
  mjv_defaultCamera(&hand_);
  hand_.type = mjCAMERA_FIXED;
  hand_.fixedcamid = mj_name2id(m, mjOBJ_CAMERA, kHandCamera);
  set_layout(layout);
}

void FramePainter::set_layout(Layout layout) {
  if (layout == Layout::kSceneHand && hand_.fixedcamid < 0) {
    throw ConfigError(std::string("--layout scene+hand: the model has no camera '") + kHandCamera +
                      "' (models/gripper.xml defines it; a scene must include that gripper)");
  }
  layout_ = layout;
  show_chart = layout == Layout::kSceneHand;
}

void FramePainter::paint(SceneRenderer& r, const mjData* d) {
  r.update(d);
  const mjData* snap = r.snapshot();
  overlay_->fill_defaults(m_, snap, state_);
  if (fill_) fill_(m_, snap, state_);
  const int w = r.width(), h = r.height();
  const int chart_h = show_chart ? std::max(h / 4, 60) : 0;
  if (show_chart && (!chart_ || chart_->width() != w || chart_->height() != chart_h)) {
    chart_ = std::make_unique<StripChart>(w, chart_h, kChartWindow, tof_max_range_,
                                          kDefaultFieldThreshold);
  }
  if (chart_) chart_->add(snap->time, state_.proximity, state_.phase);

  const bool hand = layout_ == Layout::kSceneHand;
  main_ = {0, chart_h, hand ? w / 2 : w, h - chart_h};
  overlay_->add_geoms(m_, snap, state_, &r.scene());
  r.render(main_);
  if (show_text) r.text(main_, mjGRID_TOPLEFT, Overlay::text(snap, state_));
  if (hand) {
    const mjrRect right{w / 2, chart_h, w - w / 2, h - chart_h};
    r.update_scene(hand_);
    overlay_->add_geoms(m_, snap, state_, &r.scene());
    r.render(right);
    if (show_text) r.text(right, mjGRID_TOPLEFT, "hand close-up");
  }
  if (show_chart) r.draw_pixels(chart_->draw().data(), {0, 0, w, chart_h});
}

}  // namespace rg
