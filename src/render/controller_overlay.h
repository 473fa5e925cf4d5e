#pragma once
// The overlay seam filled from the grasp controller's status: which potential fields act (in
// eq. (2)'s ray order) and the phase, with the trigger or re-grasp kind.

#include <string>

#include "control/grasp_phase.h"
#include "render/overlay.h"

namespace rg {

// `status` is read at each frame (it must outlive the returned callback).
inline OverlayFill overlay_from(const GraspStatus& status) {
  return [&status](const mjModel*, const mjData*, OverlayState& o) {
    const auto& f = status.field_active;
    o.field_active = {f[0][0], f[0][1], f[0][2], false, f[1][2], f[1][1], f[1][0]};
    o.phase = to_string(status.phase);
    const bool triggered = status.phase == GraspPhase::kAim || status.phase == GraspPhase::kClosing;
    if (triggered && status.regrasps == 0) {
      o.phase += std::string(" (") + to_string(status.trigger) + ")";
    }
    if (status.phase == GraspPhase::kRegrasp && status.regrasps > 0) {
      o.phase +=
          std::string(" (") + to_string(status.regrasp_kinds[(status.regrasps - 1) % 8]) + ")";
    }
  };
}

}  // namespace rg
