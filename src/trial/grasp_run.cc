#include "trial/grasp_run.h"

#include <cmath>

#include "trial/controller_factory.h"

namespace rg {
namespace {

void print_sensors(std::FILE* log, const TrialTick& t) {
  std::fprintf(log, "t=%5.2f s %-9s ToF [m]:", t.state.time, to_string(t.status.phase));
  for (double d : t.sensors.proximity) std::fprintf(log, " %5.3f", d);
  for (int f = 0; f < 2; ++f) {
    const auto& tip = t.sensors.tip[f];
    std::fprintf(log, "  %s F=(%5.2f %5.2f %5.2f) N", f == 0 ? "L" : "R", tip.force[0],
                 tip.force[1], tip.force[2]);
  }
  std::fprintf(log, "\n");
}

}  // namespace

TrialResult run_grasp(const Scenario& s, const GraspRunSpec& spec, std::FILE* log,
                      const std::function<void(SimBackend&)>& attach, GraspStatus* live) {
  const ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  if (log) {
    std::fprintf(log, "%s controller, %s displaced (%.1f, %.1f) mm from the nominal location\n",
                 to_string(spec.kind), s.object.kind.c_str(), spec.offset[0] * 1e3,
                 spec.offset[1] * 1e3);
    std::fprintf(log, "proximity order: out_l fwd_l in_l palm in_r fwd_r out_r\n");
  }
  GraspPhase last = GraspPhase::kDone;
  double next_print = 0.0;
  auto observe = [&](const TrialTick& t) {
    if (live) *live = t.status;
    if (!log) return;
    if (t.status.phase != last) {
      std::fprintf(log, "t=%5.2f s -> %s", t.state.time, to_string(t.status.phase));
      const bool triggered =
          t.status.phase == GraspPhase::kAim || t.status.phase == GraspPhase::kClosing;
      if (triggered && t.status.regrasps == 0) {
        std::fprintf(log, " (trigger: %s)", to_string(t.status.trigger));
      }
      if (t.status.phase == GraspPhase::kRegrasp) {
        std::fprintf(log, " (%s)", to_string(t.status.regrasp_kinds[(t.status.regrasps - 1) % 8]));
      }
      std::fprintf(log, "\n");
      last = t.status.phase;
    }
    if (t.state.time >= next_print - 1e-9) {
      print_sensors(log, t);
      next_print += 0.25;
    }
  };
  return runner.run(spec.kind, spec.offset, spec.seed, observe, attach);
}

ReflexRunPlan reflex_run_plan(const Scenario& s) {
  const ControllerKind kind = controller_kind(s.controller.kind);
  const ModelPtr model = build_model(s);  // measured for the goal, never simulated here
  ReflexRunPlan plan;
  plan.controller = to_string(kind);
  plan.config = make_controller_config(s, kind);
  plan.goal = GraspTrialRunner(model.get(), s).goal();
  plan.time_limit = s.task.time_limit;
  return plan;
}

TrialResult run_grasp(const Scenario& s, std::FILE* log,
                      const std::function<void(SimBackend&)>& attach, GraspStatus* live) {
  return run_grasp(s, {controller_kind(s.controller.kind), s.object.offset, s.seed}, log, attach,
                   live);
}

void print_grasp_outcome(std::FILE* out, const TrialResult& r) {
  const TrialRecord& rec = r.record;
  std::fprintf(out,
               "outcome: %s (%s controller; trigger %s, %d re-grasps%s%s, grasp at %.2f s, "
               "peak fingertip force %.2f N, %.2f s simulated)%s%s\n",
               to_string(rec.outcome), rec.controller.c_str(), rec.trigger.c_str(), rec.regrasps,
               rec.regrasp_kinds.empty() ? "" : ": ", rec.regrasp_kinds.c_str(), rec.time_to_grasp,
               rec.peak_force, rec.trial_time,
               rec.fault.empty() ? "" : " fault: ", rec.fault.c_str());
  // what the success rule looked at (grasp_trial.cc), for explaining the outcome
  std::fprintf(out, "object: first finger contact ");
  if (rec.first_contact_time < 0) {
    std::fprintf(out, "never");
  } else {
    std::fprintf(out, "at %.3f s", rec.first_contact_time);
  }
  if (std::isfinite(rec.grasp_dx_mm)) {
    std::fprintf(out, "; at lift (%.1f, %.1f, %.1f) mm from the palm", rec.grasp_dx_mm,
                 rec.grasp_dy_mm, rec.grasp_dz_mm);
  } else {
    std::fprintf(out, "; no lift");
  }
  if (rec.release_contacts >= 0) {
    std::fprintf(out, "; %d finger contacts at release, then moved %.1f mm", rec.release_contacts,
                 rec.set_down_mm);
  }
  std::fprintf(out, "; ended %.1f mm from the place position, tilted %.1f deg\n",
               rec.place_error_mm, rec.obj_end_tilt_deg);
  if (rec.regrasps > 0) std::fprintf(out, "re-grasp reasons: %s\n", rec.regrasp_reasons.c_str());
  if (rec.ik_unreachable > 0) {
    std::fprintf(out, "finger IK targets out of reach (nearest reachable used instead): %d\n",
                 rec.ik_unreachable);
  }
  if (rec.aim_assumed > 0) {
    std::fprintf(out,
                 "aimed closes with no object seen between the tips (assumed on the palm's axis, "
                 "default radius): %d\n",
                 rec.aim_assumed);
  }
  if (rec.aim_circle_limited > 0) {
    std::fprintf(out,
                 "aimed closes whose seen circle was limited (radius clamped to 1-8 cm, or the "
                 "palm ray beside it): %d\n",
                 rec.aim_circle_limited);
  }
  if (rec.arm_ik_held > 0 || rec.arm_plans_unreachable > 0) {
    std::fprintf(out,
                 "arm: %d controller ticks held the last joint target (palm pose out of reach), "
                 "%d planned paths not reachable\n",
                 rec.arm_ik_held, rec.arm_plans_unreachable);
  }
  if (rec.command_violations > 0) {
    std::fprintf(out, "commands outside joint or torque limits: %d (first at %s)\n",
                 rec.command_violations, r.first_command_violation.c_str());
  }
  hw::ClampCounts clamps;
  for (int k = 0; k < hw::kClampKinds; ++k)
    clamps.n[k] = static_cast<std::uint64_t>(rec.wire_clamps[k]);
  if (clamps.total() > 0) {
    std::fprintf(out, "command fields the wire clamped (sim.wire_codecs): %llu (%s)\n",
                 static_cast<unsigned long long>(clamps.total()),
                 hw::clamp_counts_text(clamps).c_str());
  }
}

}  // namespace rg
