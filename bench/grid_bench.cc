// Speed of the grid study's unit of work: one pick-and-place trial per controller, at the
// nominal location (a full trial) and far off it (an early failure). Reports simulated seconds
// per wall second; the study prints the same figure for a whole sweep. The same trials without
// the contact prefilter (sim/contact_prefilter.h) measure what it saves in the same run.

#include <benchmark/benchmark.h>

#include "scenario/scenario_loader.h"
#include "sim/contact_prefilter.h"
#include "sim/scene_builder.h"
#include "trial/grasp_trial.h"

namespace rg {
namespace {

// range(2) 0: MuJoCo's own contype/conaffinity filter only (the same contacts, more narrowphase)
void BM_GraspTrial(benchmark::State& state) {
  const auto kind = static_cast<ControllerKind>(state.range(0));
  const double dx = state.range(1) * 1e-3;
  const Scenario s = load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml");
  const ModelPtr model = build_model(s);
  const GraspTrialRunner runner(model.get(), s);
  mjcb_contactfilter = state.range(2) ? contact_prefilter : nullptr;
  double simulated = 0.0;
  for (auto _ : state) {
    const TrialResult r = runner.run(kind, {dx, 0.0}, 1);
    simulated += r.simulated;
    benchmark::DoNotOptimize(r.record.success);
  }
  install_contact_prefilter();
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// controller (0 baseline, 1 partial, 2 full) x object offset [mm] x prefilter, and the full
// controller at the nominal location without the prefilter
BENCHMARK(BM_GraspTrial)
    ->ArgsProduct({{0, 1, 2}, {0, 100}, {1}})
    ->Args({2, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rg

BENCHMARK_MAIN();
