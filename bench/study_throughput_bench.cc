// Throughput of the grid study on 1 and 2 worker threads: a coarse grid over the study's whole
// range (0.1 m step: 12 cells x 3 controllers, misses, drops and successes mixed as in the real
// study), run by run_grid_study into a fresh directory each iteration, outputs included. Trials
// per wall second at 2 jobs over twice those at 1 job is the parallel efficiency. CPU seconds per
// trial (the process's user + system time) tell the program's own scaling apart from a machine
// shared with other work: they stay flat when the threads do not slow each other down.

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <filesystem>
#include <string>

#include "bench/private_temp_dir.h"
#include "results/peak_memory.h"
#include "scenario/scenario_loader.h"
#include "study/grid_study.h"

namespace rg {
namespace {

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return s(u.ru_utime) + s(u.ru_stime);
}

void BM_GridStudy(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const Scenario s =
      load_scenario(std::string(RG_SOURCE_DIR) + "/scenarios/grid_cup.yaml", {"grid.step=0.1"});
  const bench::PrivateTempDir tmp("rg_study_throughput_");
  const std::filesystem::path dir = tmp.path() / ("jobs_" + std::to_string(jobs));
  GridStudyOptions o;
  o.scenario_name = "scenarios/grid_cup.yaml";
  o.jobs = jobs;
  o.out_dir = dir.string();
  o.progress = false;
  double trials = 0, simulated = 0, wall = 0, cpu = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    const double c0 = process_cpu_s();
    const GridStudyReport r = run_grid_study(s, o);
    cpu += process_cpu_s() - c0;
    state.SetIterationTime(r.wall_s);
    trials += r.trials_run;
    simulated += r.simulated_s;
    wall += r.wall_s;
  }
  std::filesystem::remove_all(dir);
  state.counters["trials_per_s"] = trials / wall;
  state.counters["sim_s_per_wall_s"] = simulated / wall;
  state.counters["cpu_s_per_trial"] = cpu / trials;
  state.counters["trials"] = trials / static_cast<double>(state.iterations());
  state.counters["peak_rss_mb"] = peak_resident_mb();
}

BENCHMARK(BM_GridStudy)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace rg

BENCHMARK_MAIN();
