#include "hw/can_run.h"

#include <cmath>

#include "experiment/single_run.h"
#include "hw/can_backend.h"
#include "hw/realtime.h"
#include "hw/transport_factory.h"

namespace rg::hw {

int run_on_can(const Scenario& scenario, const CanRunOptions& options, std::FILE* log) {
  const RealtimeMode mode = parse_realtime_mode(options.realtime);
  CanBackend backend(open_transport(options.transport, options.iface, BusSide::kController),
                     default_can_config(scenario));
  // before the loop: locking and priority must not happen between two cycles
  const RealtimeResult rt = apply_realtime(mode);
  std::fprintf(log, "%s\n", rt.summary.c_str());
  // TODO(lead): the reflex controller's loop replaces the scripted demo here.
  const DemoLoopResult r = run_demo_loop(backend, scenario, log);
  std::fprintf(
      log, "\noutcome (measured): contact L=%s R=%s, fingertip |F| L=%.2f N R=%.2f N\n%s\n",
      r.sensors.tip[0].in_contact ? "yes" : "no", r.sensors.tip[1].in_contact ? "yes" : "no",
      std::hypot(r.sensors.tip[0].force[0], r.sensors.tip[0].force[1], r.sensors.tip[0].force[2]),
      std::hypot(r.sensors.tip[1].force[0], r.sensors.tip[1].force[1], r.sensors.tip[1].force[2]),
      backend.report().c_str());
  return backend.fault().empty() ? 0 : 1;
}

}  // namespace rg::hw
