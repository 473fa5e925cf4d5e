#include "control/grasp_trigger.h"

namespace rg {

const char* to_string(TriggerCause cause) {
  switch (cause) {
    case TriggerCause::kNear:
      return "near";
    case TriggerCause::kTips:
      return "tips";
    case TriggerCause::kOcclude:
      return "occlude";
    case TriggerCause::kTarget:
      return "target";
    case TriggerCause::kNone:
      break;
  }
  return "none";
}

TriggerConditions trigger_conditions(const SensorFrame& s, const std::array<double, 2>& q_tip,
                                     const ReflexParams& p) {
  TriggerConditions c;
  c.near = s.proximity[kPalm] < p.d_near;
  c.far = s.proximity[kPalm] < p.d_far;
  c.tips = q_tip[0] < p.theta_close && q_tip[1] < p.theta_close;
  c.occlude = s.proximity[kFwdL] < p.d_occlude || s.proximity[kFwdR] < p.d_occlude;
  return c;
}

TriggerCause trigger_cause(const TriggerConditions& c) {
  if (c.near) return TriggerCause::kNear;
  if (c.far && c.tips) return TriggerCause::kTips;
  if (c.occlude) return TriggerCause::kOcclude;
  return TriggerCause::kNone;
}

}  // namespace rg
