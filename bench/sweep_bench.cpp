// Sweep throughput: a whole `skidpad sweep` (plan, worker processes, rows, results files and
// figures) of 24 MuJoCo runs of a 1 m circle, 20 s simulated each, at --jobs 1 and --jobs 2.
// runs_per_s at jobs 2 over jobs 1 is the speed-up; every friction passes, so no bisection
// runs are added and both sweeps do the same 24 runs.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "skidpad/study/sweep.hpp"

namespace {

using namespace skidpad;
namespace fs = std::filesystem;

const char* const circle = R"(
[reference]
v_yr = 1.0
v_thetar = 1.0
[initial]
v_y = 1.0
v_theta = 1.0
[simulation]
duration = 20.0
[metrics]
settle_time = 10.0
)";

constexpr int runs = 24;

void BM_Sweep(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("skidpad_sweep_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "circle.toml") << circle;
  SweepOptions o;
  o.scenario = dir / "circle.toml";
  o.mu = "0.3:1.0:" + std::to_string(runs);
  o.jobs = static_cast<unsigned>(state.range(0));
  std::ostringstream progress;
  int iteration = 0;
  for (auto _ : state) {
    o.out = dir / ("out" + std::to_string(iteration++));
    const SweepReport r = run_sweep(o, progress, false);
    if (r.ran != runs) state.SkipWithError("the sweep did not do every run");
    state.PauseTiming();
    fs::remove_all(o.out);
    state.ResumeTiming();
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  fs::remove_all(dir);
}

BENCHMARK(BM_Sweep)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(8.0);

}  // namespace

BENCHMARK_MAIN();
