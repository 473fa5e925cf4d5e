#pragma once
// Collision avoidance and contour following: the virtual potential fields of eqs. (3)-(5).
//
// Per fingertip, F = sum over {out, forward, in} of alpha_i K_i (d_i - d_i^des) e_i, with
// alpha_i = (d_i < d_i^thresh) (eq. 4). Out and forward fields have d^des = d^thresh, so they only
// repel; the inward field's d^des < d^thresh makes it attract between d^des and d^thresh and
// repel closer in, so the tip holds d^des from the object's surface (contour following).

#include <Eigen/Core>
#include <array>

#include "control/reflex_params.h"
#include "core/sensor_frame.h"

namespace rg {

struct FieldDirections {
  Eigen::Vector3d out, forward, in;  // unit vectors of the three ToF rays, gripper frame
};

struct FingertipField {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // [N], gripper frame
  std::array<bool, 3> active{};                     // out, forward, in (eq. 4)
  bool any() const { return active[0] || active[1] || active[2]; }
};

// `distance` = (d_out, d_forward, d_in) [m] of one fingertip. Which fields may act: collision
// avoidance switches the out/forward fields, contour following the inward one.
FingertipField potential_field(const std::array<double, 3>& distance, const FieldDirections& e,
                               const ReflexParams& p, bool avoidance, bool contour);

// The three readings of finger f, out of eq. (2)'s proximity vector: (out, forward, in).
std::array<double, 3> finger_proximity(const SensorFrame& sensors, int finger);

}  // namespace rg
