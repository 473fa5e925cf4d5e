#pragma once
// Time-of-flight proximity synthesis: one ray per emitter site along the site's +z, read exactly as
// mj_ray would (it ignores the emitter's own body, as MuJoCo's rangefinder does, and geoms with
// alpha 0), but testing only the geoms whose bounding sphere the ray reaches within range. A miss,
// or a hit beyond the sensor's range, reads max range, as the VL6180X-class sensors report.

#include <mujoco/mujoco.h>

#include <array>

#include "core/sensor_frame.h"
#include "sim/platform_map.h"

namespace rg {

void measure_tof(const mjModel* m, const mjData* d, const PlatformMap& map, double max_range,
                 std::array<double, kNumProximity>& distance);

}  // namespace rg
