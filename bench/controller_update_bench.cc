// Cost of one GraspController::update() on realistic inputs: the (state, sensors) of every tick of
// a simulated trial at the nominal location are recorded once, then replayed into a fresh
// controller of the same kind (the controller is pure, so the replay takes the trial's path
// through every phase). Each call is timed on its own, so the counters give the median and the
// 99th percentile per call; a replaced operator new counts heap allocations inside update().

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/scene_builder.h"
#include "trial/controller_factory.h"
#include "trial/grasp_trial.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rg {
namespace {

struct Tick {
  RobotState state;
  SensorFrame sensors;
};

struct RecordedTrial {
  Scenario scenario;
  Goal goal;
  std::vector<Tick> ticks;
};

RecordedTrial record_trial(ControllerKind kind) {
  RecordedTrial r;
  r.scenario = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  const ModelPtr model = build_model(r.scenario);
  const GraspTrialRunner runner(model.get(), r.scenario);
  r.goal = runner.goal();
  runner.run(kind, {0.0, 0.0}, 1, [&](const TrialTick& t) {
    r.ticks.push_back({t.state, t.sensors});
  });
  return r;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void BM_ControllerUpdate(benchmark::State& state) {
  const auto kind = static_cast<ControllerKind>(state.range(0));
  const RecordedTrial trial = record_trial(kind);
  const GraspControllerConfig config = make_controller_config(trial.scenario, kind);
  const PlatformGeometry geometry;
  auto controller = std::make_unique<GraspController>(geometry, config);
  std::vector<double> ns;
  ns.reserve(1 << 22);
  std::size_t i = 0;
  long allocations = 0;
  for (auto _ : state) {
    if (i == trial.ticks.size()) {  // the trial is over: replay it into a fresh controller
      i = 0;
      controller = std::make_unique<GraspController>(geometry, config);
    }
    const Tick& tick = trial.ticks[i++];
    g_allocations = 0;
    g_counting = true;
    const auto t0 = std::chrono::steady_clock::now();
    const JointCommand cmd = controller->update(tick.state, tick.sensors, trial.goal);
    const auto t1 = std::chrono::steady_clock::now();
    g_counting = false;
    allocations += g_allocations;
    benchmark::DoNotOptimize(cmd);
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    if (ns.size() < ns.capacity()) ns.push_back(dt * 1e9);
  }
  state.counters["median_ns"] = percentile(ns, 0.5);
  state.counters["p99_ns"] = percentile(ns, 0.99);
  state.counters["max_ns"] = percentile(ns, 1.0);
  state.counters["allocs_per_call"] =
      static_cast<double>(allocations) / static_cast<double>(state.iterations());
  state.counters["ticks_per_trial"] = static_cast<double>(trial.ticks.size());
}

// controller: 0 baseline, 2 full (partial is the full one with re-grasping off)
BENCHMARK(BM_ControllerUpdate)->Arg(0)->Arg(2)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rg

BENCHMARK_MAIN();
