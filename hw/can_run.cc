#include "hw/can_run.h"

#include <cmath>

#include "control/grasp_controller.h"
#include "core/error.h"
#include "experiment/controller_factory.h"
#include "experiment/grasp_trial.h"
#include "hw/can_backend.h"
#include "hw/realtime.h"
#include "hw/transport_factory.h"
#include "sim/scene_builder.h"

namespace rg::hw {

Goal reflex_goal(const Scenario& scenario) {
  // the trial runner computes the sim's goal; reusing it keeps hardware and sim commanding the
  // same point (the model is only measured, never simulated here)
  const ModelPtr model = build_model(scenario);
  return GraspTrialRunner(model.get(), scenario).goal();
}

ReflexRunResult run_reflex_loop(Backend& backend, const Scenario& s, std::FILE* log) {
  const Goal goal = reflex_goal(s);
  const ControllerKind kind = controller_kind(s.controller.kind);
  GraspController controller(PlatformGeometry{}, make_controller_config(s, kind));
  std::fprintf(log,
               "controller %s: target (%.3f, %.3f, %.3f), place (%.3f, %.3f), yaw %.2f rad, "
               "time limit %.1f s\n",
               to_string(kind), goal.target[0], goal.target[1], goal.target[2], goal.place[0],
               goal.place[1], goal.approach_yaw, s.task.time_limit);
  backend.configure();
  backend.activate();

  ReflexRunResult r;
  GraspPhase phase = controller.status().phase;
  std::fprintf(log, "t=%7.3f s  %s\n", 0.0, to_string(phase));
  while (true) {
    r.stopped_by = backend.read(r.state, r.sensors);
    if (r.stopped_by != Status::kOk) break;
    if (r.state.time >= s.task.time_limit) {
      r.timed_out = true;
      break;
    }
    const JointCommand cmd = controller.update(r.state, r.sensors, goal);
    if (controller.status().phase != phase) {
      phase = controller.status().phase;
      std::fprintf(log, "t=%7.3f s  %s\n", r.state.time, to_string(phase));
    }
    r.stopped_by = backend.write(cmd);
    if (r.stopped_by != Status::kOk || controller.status().finished()) break;
  }
  backend.deactivate();
  r.status = controller.status();

  const GraspStatus& st = r.status;
  auto norm = [](const FingertipContact& c) {
    return std::hypot(c.force[0], c.force[1], c.force[2]);
  };
  std::fprintf(
      log,
      "\noutcome (controller): %s%s after %.2f s, trigger %s at %.2f s, grasp at %.2f s, "
      "%d re-grasp(s); contact L=%s R=%s, fingertip |F| L=%.2f N R=%.2f N\n",
      to_string(st.phase), r.timed_out ? " (time limit)" : "", r.state.time, to_string(st.trigger),
      st.trigger_time, st.grasp_time, st.regrasps, r.sensors.tip[0].in_contact ? "yes" : "no",
      r.sensors.tip[1].in_contact ? "yes" : "no", norm(r.sensors.tip[0]), norm(r.sensors.tip[1]));
  return r;
}

int run_on_can(const Scenario& scenario, const CanRunOptions& options, std::FILE* log) {
  const RealtimeMode mode = parse_realtime_mode(options.realtime);
  CanConfig config = default_can_config(scenario.hw, scenario.rates.controller_hz,
                                        scenario.sensors.contact_force_floor);
  if (!(options.watchdog_ms > 0.0)) {
    throw ConfigError("--watchdog-ms: must be > 0 (default 10)");
  }
  config.watchdog_timeout = options.watchdog_ms * 1e-3;
  OpenBuses buses =
      open_buses({options.transport, options.iface, options.board_transport, options.board_iface},
                 BusSide::kController);
  CanBackend backend(std::move(buses.arm), std::move(buses.board), config);
  // before the loop: locking and priority must not happen between two cycles
  const RealtimeResult rt = apply_realtime(mode);
  std::fprintf(log, "%s\n", rt.summary.c_str());
  run_reflex_loop(backend, scenario, log);
  std::fprintf(log, "%s\n", backend.report().c_str());
  return backend.fault().empty() ? 0 : 1;
}

}  // namespace rg::hw
