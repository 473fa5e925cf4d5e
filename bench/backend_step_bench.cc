// The harness's cost on top of MuJoCo: SimBackend controller periods (write: clamp, arm and finger
// PD on their schedules, mj_step1/mj_step2, ToF rays and fingertip forces at the sensor rate,
// warning checks; read: state, coupling, the sensor pipeline) beside raw mj_step on the same
// composed model from the same state, for the same number of physics steps.
//
// The state is a snapshot of a full-controller trial at the nominal location (on a tick whose
// schedules line up with a fresh backend's), in two scenes: the arm approaching (no contacts)
// and the cup held in transport (fingertip and table contacts). The harness replays the trial's
// next commands; raw mj_step replays the ctrl the harness applied at every step, so both follow
// the same trajectory (checked bit for bit before timing). The median CPU time per physics step
// of the two (this thread's CPU clock, so time the scheduler gives other processes on a shared
// machine is not counted), divided, is the harness overhead; wall time is reported beside it.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <utility>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

constexpr int kPeriods = 30;  // controller periods per iteration: 100 physics steps at 300 Hz

struct Scene {
  Scenario scenario;
  ModelPtr model;
  DataPtr snapshot;
  std::vector<JointCommand> commands;  // the trial's commands from the snapshot on
  std::vector<mjtNum> ctrl;            // what the harness applied, per physics step
  int steps = 0;
};

void die(const char* what) {
  std::fprintf(stderr, "backend_step_bench: %s\n", what);
  std::abort();
}

// tick_min: the first tick (at 300 Hz) that may be captured, in `phase`
Scene capture(GraspPhase phase, int tick_min) {
  Scene sc;
  sc.scenario = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  sc.model = build_model(sc.scenario);
  const mjModel* m = sc.model.get();
  sc.snapshot.reset(mj_makeData(m));
  const GraspTrialRunner runner(m, sc.scenario);
  int tick = 0;
  bool captured = false;
  runner.run(ControllerKind::kFull, {0.0, 0.0}, 1, [&](const TrialTick& t) {
    if (captured && static_cast<int>(sc.commands.size()) < kPeriods) {
      sc.commands.push_back(t.backend.latched_command());  // the previous tick's, clamped
    }
    // every 3rd tick starts on a physics step where every rate schedule restarts (10 steps)
    if (!captured && t.status.phase == phase && tick >= tick_min && tick % 3 == 0) {
      mj_copyData(sc.snapshot.get(), m, t.backend.data());
      captured = true;
    }
    ++tick;
  });
  if (static_cast<int>(sc.commands.size()) < kPeriods) die("the trial never reached the scene");
  // the harness once, recording ctrl at every step; then raw mj_step must land on the same state
  SimBackend backend(m, sc.scenario, 1);
  backend.activate();
  mj_copyData(backend.mutable_data(), m, sc.snapshot.get());
  backend.set_observer(1.0 / m->opt.timestep, [&](const mjModel*, const mjData* d) {
    sc.ctrl.insert(sc.ctrl.end(), d->ctrl, d->ctrl + m->nu);
  });
  RobotState state;
  SensorFrame sensors;
  for (const JointCommand& c : sc.commands) {
    if (backend.write(c) != Status::kOk) die(backend.fault().c_str());
    backend.read(state, sensors);
  }
  sc.steps = static_cast<int>(sc.ctrl.size()) / m->nu;
  DataPtr raw(mj_makeData(m));
  mj_copyData(raw.get(), m, sc.snapshot.get());
  for (int i = 0; i < sc.steps; ++i) {
    mju_copy(raw->ctrl, sc.ctrl.data() + i * m->nu, m->nu);
    mj_step(m, raw.get());
  }
  const mjData* h = backend.data();
  if (std::memcmp(raw->qpos, h->qpos, sizeof(mjtNum) * m->nq) != 0 ||
      std::memcmp(raw->qvel, h->qvel, sizeof(mjtNum) * m->nv) != 0) {
    die("raw mj_step and the harness diverged: they would not simulate the same scene");
  }
  return sc;
}

const Scene& scene(int which) {
  static const Scene approach = capture(GraspPhase::kApproach, 300);
  static const Scene transport = capture(GraspPhase::kTransport, 0);
  return which == 0 ? approach : transport;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// per-iteration samples, per physics step
struct StepTimes {
  std::vector<double> cpu_ns, wall_ns;
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// CPU and wall time of `run`, which simulates sc.steps physics steps, per step [ns]
template <typename Run>
std::pair<double, double> time_per_step(const Scene& sc, Run run) {
  const double c0 = thread_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = thread_cpu_s() - c0;
  return {cpu * 1e9 / sc.steps, wall * 1e9 / sc.steps};
}

// Each iteration runs the harness and raw mj_step once each, one after the other, so a change in
// the machine's load hits both alike; the manual time is the pair's.
void BM_HarnessVsRawStep(benchmark::State& state) {
  const Scene& sc = scene(static_cast<int>(state.range(0)));
  const mjModel* m = sc.model.get();
  SimBackend backend(m, sc.scenario, 1);
  backend.activate();
  DataPtr raw(mj_makeData(m));
  RobotState robot;
  SensorFrame sensors;
  StepTimes harness, direct;
  for (auto _ : state) {
    mj_copyData(backend.mutable_data(), m, sc.snapshot.get());
    const auto h = time_per_step(sc, [&] {
      for (const JointCommand& c : sc.commands) {
        backend.write(c);
        backend.read(robot, sensors);
      }
    });
    mj_copyData(raw.get(), m, sc.snapshot.get());
    const auto r = time_per_step(sc, [&] {
      for (int i = 0; i < sc.steps; ++i) {
        mju_copy(raw->ctrl, sc.ctrl.data() + i * m->nu, m->nu);
        mj_step(m, raw.get());
      }
    });
    state.SetIterationTime((h.second + r.second) * sc.steps * 1e-9);
    harness.cpu_ns.push_back(h.first);
    harness.wall_ns.push_back(h.second);
    direct.cpu_ns.push_back(r.first);
    direct.wall_ns.push_back(r.second);
  }
  if (!backend.fault().empty()) state.SkipWithError(backend.fault().c_str());
  const double hc = median(harness.cpu_ns), rc = median(direct.cpu_ns);
  state.counters["harness_cpu_ns_per_step"] = hc;
  state.counters["raw_cpu_ns_per_step"] = rc;
  state.counters["harness_wall_ns_per_step"] = median(harness.wall_ns);
  state.counters["raw_wall_ns_per_step"] = median(direct.wall_ns);
  state.counters["overhead_ratio"] = hc / rc;
  state.counters["steps_per_iter"] = sc.steps;
  state.counters["contacts"] = raw->ncon;
}

// scene: 0 approach (free space), 1 transport (cup held)
BENCHMARK(BM_HarnessVsRawStep)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rg

BENCHMARK_MAIN();
