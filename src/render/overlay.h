#pragma once
// Overlays that explain the reflexes in a rendered frame: each ToF ray from its emitter site
// along the site's +z with its reading as length, coloured by whether its potential field is
// active; the fingertips' contact points with the force each tip applies as an arrow; and a text
// line with the simulated time and the controller's phase. Arrows end at the contact point (their
// tail lies behind the fingertip), so they stay visible outside the object.
//
// The controller is the seam: a caller may pass an OverlayFill that overwrites the defaults
// (readings cast with mj_ray from the rendered state, field active below Table I's 0.09 m,
// phase empty) from what its controller knows.

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <string>

#include "core/sensor_frame.h"
#include "sim/platform_map.h"

namespace rg {

// Table I: a ToF potential field acts below this distance [m].
inline constexpr double kDefaultFieldThreshold = 0.09;

struct OverlayState {
  std::array<double, kNumProximity> proximity{};   // [m] drawn ray lengths, eq. (2) order
  std::array<bool, kNumProximity> field_active{};  // the ray's potential field is active
  std::string phase;                               // controller state (approach, triggered, ...)
};

// Called for each frame with the rendered state and the defaults already filled in.
using OverlayFill = std::function<void(const mjModel*, const mjData*, OverlayState&)>;

class Overlay {
 public:
  // Throws ConfigError when `m` is not the platform (names from models/README.md).
  Overlay(const mjModel* m, double tof_max_range);

  void fill_defaults(const mjModel* m, const mjData* d, OverlayState& state) const;
  // Appends the ray, contact and force geoms to `scene` (as decor: they have no segmentation id).
  void add_geoms(const mjModel* m, const mjData* d, const OverlayState& state,
                 mjvScene* scene) const;
  static std::string text(const mjData* d, const OverlayState& state);

  double force_scale = 0.01;  // [m/N] arrow length per newton
  double max_arrow = 0.08;    // [m] longest arrow drawn
  // what add_geoms draws (the viewer toggles them)
  bool rays = true, contacts = true, forces = true;

 private:
  PlatformMap map_;
  double tof_max_range_;
};

}  // namespace rg
