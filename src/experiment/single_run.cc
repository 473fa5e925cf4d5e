#include "experiment/single_run.h"

#include "control/arm_tracker.h"
#include "control/cartesian_trajectory.h"
#include "core/controller.h"
#include "core/error.h"
#include "sim/sim_backend.h"

namespace rg {
namespace {

// The demo's script: track home -> pre-grasp, hold the open hand, then close it.
class DemoController final : public Controller {
 public:
  DemoController(const Scenario& s, const PlatformGeometry& g)
      : s_(s), tracker_(g.arm, {s.arm.kp, s.arm.kd, s.arm.gravity_compensation}) {
    trajectory_.reset({Eigen::Vector3d(s.arm.home_palm.data()), 0.0});
    trajectory_.add({Eigen::Vector3d(s.run.pregrasp.data()), 0.0}, s.run.move_time);
  }
  double close_time() const { return s_.run.move_time + 0.3; }

  JointCommand update(const RobotState& state, const SensorFrame&, const Goal&) override {
    JointCommand cmd;
    tracker_.track(trajectory_.sample(state.time), state.arm_q, {}, cmd);
    const bool closing = state.time >= close_time();
    for (int i = 0; i < kFingerJoints; ++i) {
      const bool abd = i % kFingerJointsPerFinger == kAbd;
      cmd.finger[i].q_des = (closing && !abd) ? 0.9 : 0.0;
      cmd.finger[i].kp = abd ? s_.finger.kp_abd : s_.finger.kp_flex;
      cmd.finger[i].kd = s_.finger.kd;
    }
    return cmd;
  }

 private:
  Scenario s_;
  ArmTracker tracker_;
  CartesianTrajectory trajectory_;
};

void print_frame(std::FILE* log, const RobotState& state, const SensorFrame& sensors) {
  std::fprintf(log, "t=%5.2f s  ToF [m]:", state.time);
  for (double d : sensors.proximity) std::fprintf(log, " %5.3f", d);
  for (int f = 0; f < 2; ++f) {
    const auto& tip = sensors.tip[f];
    std::fprintf(log, "  %s F=(%5.2f %5.2f %5.2f) N th=%5.1f ph=%5.1f deg", f == 0 ? "L" : "R",
                 tip.force[0], tip.force[1], tip.force[2], tip.theta * 57.2958, tip.phi * 57.2958);
  }
  std::fprintf(log, "\n");
}

}  // namespace

SingleRunReport run_single_demo(const Scenario& s, std::FILE* log,
                                const std::function<void(SimBackend&)>& attach) {
  const PlatformGeometry geometry;
  ModelPtr model = build_model(s);
  SimBackend backend(model.get(), s, s.seed);
  backend.place_object("object", s.task.target_xy[0] + s.object.offset[0],
                       s.task.target_xy[1] + s.object.offset[1], s.object.yaw, s.scene.surface_z);
  const ArmIkResult home =
      solve_arm_ik_horizontal(geometry.arm, Eigen::Vector3d(s.arm.home_palm.data()), 0.0);
  if (!home.success) {
    throw ConfigError(std::string("arm.home_palm: no IK solution (") + to_string(home.status) +
                      "); choose a palm position inside the workspace");
  }
  std::array<double, kArmJoints> arm_q{};
  for (int i = 0; i < kArmJoints; ++i) arm_q[i] = home.q[i];
  backend.reset(arm_q, {});
  if (attach) attach(backend);
  const DemoLoopResult loop = run_demo_loop(backend, s, log);
  SingleRunReport report;
  report.fault = backend.fault();
  const mjData* d = backend.data();
  const double* p = d->site_xpos + 3 * backend.map().palm_site;
  report.palm_error = (Eigen::Vector3d(p) - Eigen::Vector3d(s.run.pregrasp.data())).norm();
  report.peak_tip_force = backend.peak_tip_force();
  report.left_contact = loop.sensors.tip[0].in_contact;
  report.right_contact = loop.sensors.tip[1].in_contact;
  return report;
}

DemoLoopResult run_demo_loop(Backend& backend, const Scenario& s, std::FILE* log) {
  const PlatformGeometry geometry;
  backend.configure();
  backend.activate();

  DemoController controller(s, geometry);
  std::fprintf(log, "proximity order: out_l fwd_l in_l palm in_r fwd_r out_r\n");
  DemoLoopResult r;
  RobotState& state = r.state;
  SensorFrame& sensors = r.sensors;
  double next_print = 0.0;
  while (backend.read(state, sensors) == Status::kOk && state.time < s.run.duration) {
    if (state.time >= next_print - 1e-9) {
      print_frame(log, state, sensors);
      next_print += 0.25;
    }
    if (backend.write(controller.update(state, sensors, Goal{})) != Status::kOk) break;
  }
  backend.deactivate();
  return r;
}

}  // namespace rg
