#pragma once
// Fingertip contact sensor synthesis from MuJoCo's contacts on the spherical tip geom: the net
// force the tip applies to what it touches, in the contact frame at the force-weighted contact
// location (theta, phi). Conventions: models/README.md and core/sensor_frame.h.

#include <mujoco/mujoco.h>

#include "core/sensor_frame.h"
#include "sim/platform_map.h"

namespace rg {

struct TipMeasurement {
  FingertipContact contact;
  double force_norm = 0.0;  // [N] |net force| (for peak-force statistics)
};

TipMeasurement measure_fingertip(const mjModel* m, const mjData* d, const PlatformMap& map,
                                 int finger, double force_floor);

// (theta, phi) of a unit direction n given in the fingertip frame, and back.
void direction_to_angles(const double n[3], double& theta, double& phi);
void angles_to_direction(double theta, double phi, double n[3]);

}  // namespace rg
