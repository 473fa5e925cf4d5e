#include "hw/can_run.h"

#include <cmath>

#include "control/grasp_controller.h"
#include "core/control_loop.h"
#include "core/error.h"
#include "hw/can_backend.h"
#include "hw/realtime.h"
#include "hw/socket_io.h"
#include "hw/transport_factory.h"

namespace rg::hw {

ReflexRunResult run_reflex_loop(Backend& backend, const ReflexRunPlan& plan, LoopPacing& pacing,
                                std::FILE* log, const std::string& records_csv) {
  const Goal& goal = plan.goal;
  GraspController controller(PlatformGeometry{}, plan.config);
  std::fprintf(log,
               "controller %s: target (%.3f, %.3f, %.3f), place (%.3f, %.3f), yaw %.2f rad, "
               "time limit %.1f s\n",
               plan.controller.c_str(), goal.target[0], goal.target[1], goal.target[2],
               goal.place[0], goal.place[1], goal.approach_yaw, plan.time_limit);
  backend.configure();
  backend.activate();

  ReflexRunResult r;
  GraspPhase phase = controller.status().phase;
  std::fprintf(log, "t=%7.3f s  %s\n", 0.0, to_string(phase));
  LoopHooks hooks;
  hooks.stop = [&](const RobotState& state, const SensorFrame&) {
    if (controller.status().finished()) return true;
    r.timed_out = state.time >= plan.time_limit;
    return r.timed_out;
  };
  hooks.observe = [&](const RobotState& state, const SensorFrame&, const JointCommand&) {
    if (controller.status().phase != phase) {
      phase = controller.status().phase;
      std::fprintf(log, "t=%7.3f s  %s\n", state.time, to_string(phase));
    }
  };
  ControlLoop loop(backend, controller, pacing, records_csv.empty() ? 0 : kFaultRecords);
  r.stopped_by = loop.run(goal, r.state, r.sensors, hooks).status;
  backend.deactivate();
  r.status = controller.status();
  if (r.stopped_by == Status::kError && !records_csv.empty()) {
    loop.records().write_csv(records_csv);
    r.records_path = records_csv;
    r.records_kept = loop.records().size();
  }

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

int run_on_can(const Scenario& scenario, const ReflexRunPlan& plan, const CanRunOptions& options,
               std::FILE* log) {
  const RealtimeMode mode = parse_realtime_mode(options.realtime);
  CanConfig config = default_can_config(scenario.hw, scenario.rates.controller_hz,
                                        scenario.sensors.contact_force_floor);
  if (!(options.watchdog_ms > 0.0)) {
    throw ConfigError("--watchdog-ms: must be > 0 (default 10)");
  }
  // a drive that would stay limp is refused before any bus is opened
  check_commandable(config);
  config.watchdog_timeout = options.watchdog_ms * 1e-3;
  OpenBuses buses =
      open_buses({options.transport, options.iface, options.board_transport, options.board_iface},
                 BusSide::kController);
  CanBackend backend(std::move(buses.arm), std::move(buses.board), config);
  backend.set_progress([log](const std::string& line) {
    std::fprintf(log, "%s\n", line.c_str());
    std::fflush(log);
  });
  // before the loop: locking and priority must not happen between two cycles
  const RealtimeResult rt = apply_realtime(mode);
  std::fprintf(log, "%s\n", rt.summary.c_str());
  DeadlinePacing pacing(1.0 / config.loop_hz, {monotonic_now, sleep_until});
  const ReflexRunResult r = run_reflex_loop(backend, plan, pacing, log, options.records);
  std::fprintf(log, "%s\npacing: %llu deadline(s) missed of %llu\n", backend.report().c_str(),
               static_cast<unsigned long long>(pacing.overruns()),
               static_cast<unsigned long long>(pacing.ticks()));
  if (backend.fault().empty()) return 0;
  // the one error line on stderr, as every failed command's (the log may be stdout)
  std::fprintf(stderr, "reflexgrasp: error: %s; the last %d ticks are in %s\n",
               backend.fault().c_str(), r.records_kept,
               r.records_path.empty() ? "(not written)" : r.records_path.c_str());
  return 1;
}

}  // namespace rg::hw
