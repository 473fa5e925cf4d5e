#include "control/potential_field.h"

namespace rg {

FingertipField potential_field(const std::array<double, 3>& d, const FieldDirections& e,
                               const ReflexParams& p, bool avoidance, bool contour) {
  FingertipField f;
  f.active = {avoidance && d[0] < p.d_out_thresh, avoidance && d[1] < p.d_fwd_thresh,
              contour && d[2] < p.d_in_thresh};
  // eq. (3) with eq. (5)'s nominal distances
  if (f.active[0]) f.force += p.k_out * (d[0] - p.d_out_thresh) * e.out;
  if (f.active[1]) f.force += p.k_fwd * (d[1] - p.d_fwd_thresh) * e.forward;
  if (f.active[2]) f.force += p.k_in * (d[2] - p.d_in_des) * e.in;
  return f;
}

std::array<double, 3> finger_proximity(const SensorFrame& s, int finger) {
  if (finger == 0) return {s.proximity[kOutL], s.proximity[kFwdL], s.proximity[kInL]};
  return {s.proximity[kOutR], s.proximity[kFwdR], s.proximity[kInR]};
}

}  // namespace rg
