#include "control/grasp_evaluator.h"

#include <cmath>

namespace rg {

GraspEvaluation evaluate_grasp(const SensorFrame& s, const std::array<double, 2>& tip_speed,
                               const ReflexParams& p) {
  GraspEvaluation e;
  e.tips_still = tip_speed[0] < p.gamma_v && tip_speed[1] < p.gamma_v;
  e.forces_ok = s.tip_valid[0] && s.tip_valid[1] && std::abs(s.tip[0].force[2]) > p.gamma_f &&
                std::abs(s.tip[1].force[2]) > p.gamma_f;
  e.object_seen = s.proximity[kPalm] < p.d_far;
  return e;
}

}  // namespace rg
