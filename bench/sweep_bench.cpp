// Sweep throughput: a whole `skidpad sweep` process (plan, worker processes, rows, results
// files and figures) of 24 MuJoCo runs of a 1 m circle, 20 s simulated each, at --jobs 1 and
// --jobs 2, against bare mj_step on the same compiled model for the same steps (24 times the
// 0.5 s rest and the 20 s run): BM_BarePhysics rolls the robot under a constant torque,
// BM_ReplayPhysics replays each run's own controls (run_replay.hpp: the runs' states, so
// their solver work). ms per run at --jobs 1 over a baseline's is the sweep's overhead;
// runs_per_s at jobs 2 over jobs 1 is the speed-up. Every friction passes, so no bisection
// runs are added. Set SKIDPAD_BEFORE to another skidpad binary to measure it beside this one
// (BM_SweepBefore).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "child_process.hpp"
#include "run_replay.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"
#include "skidpad/study/sweep_grid.hpp"

namespace skidpad {
namespace {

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
const std::string mu_range = "0.3:1.0:" + std::to_string(runs);

fs::path bench_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("skidpad_sweep_bench_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "circle.toml") << circle;
    return d;
  }();
  return dir;
}

// runs_per_s and ms_per_run over the iterations' runs.
void per_run_counters(benchmark::State& state) {
  const double n = static_cast<double>(runs) * static_cast<double>(state.iterations());
  state.counters["runs_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["ms_per_run"] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void sweep(benchmark::State& state, const std::string& binary) {
  const fs::path dir = bench_dir();
  int iteration = 0;
  for (auto _ : state) {
    const fs::path out = dir / ("out" + std::to_string(iteration++));
    if (bench::run_child({binary, "sweep", (dir / "circle.toml").string(), "--mu", mu_range,
                          "--jobs", std::to_string(state.range(0)), "--out", out.string()}) < 0.0)
      state.SkipWithError("the sweep failed");
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
  }
  per_run_counters(state);
}

void BM_Sweep(benchmark::State& state) { sweep(state, SKIDPAD_BINARY); }

void BM_BarePhysics(benchmark::State& state) {
  const Scenario s = load_scenario(bench_dir() / "circle.toml", {"simulation.plant=\"mujoco\""});
  const MujocoPlant plant(s.mujoco, s.robot, s.initial, s.controller.te);
  ModelPtr m(mj_copyModel(nullptr, plant.model()));
  DataPtr d = make_data(m.get());
  const long steps = std::lround((0.5 + s.simulation.duration) / m->opt.timestep);
  for (auto _ : state) {
    for (int r = 0; r < runs; ++r) {
      mj_copyData(d.get(), m.get(), plant.data());
      d->ctrl[0] = d->ctrl[1] = 0.03;  // about the damping compensation at 1 m/s [N m]
      for (long i = 0; i < steps; ++i) mj_step(m.get(), d.get());
      benchmark::DoNotOptimize(d->qpos[0]);
    }
  }
  per_run_counters(state);
}

void BM_ReplayPhysics(benchmark::State& state) {
  // Recorded once per process: a benchmark with a minimum time is invoked more than once.
  static std::vector<bench::RunReplay> replays = [] {
    std::vector<bench::RunReplay> r;
    for (const std::string& mu : parse_value_list(mu_range, "--mu"))
      r.emplace_back(load_scenario(bench_dir() / "circle.toml",
                                   {"simulation.plant=\"mujoco\"", "mujoco.mu=" + mu}));
    return r;
  }();
  std::vector<DataPtr> data;
  for (const bench::RunReplay& replay : replays) data.push_back(make_data(replay.model()));
  for (auto _ : state) {
    for (std::size_t r = 0; r < replays.size(); ++r) replays[r].replay(data[r].get());
    benchmark::DoNotOptimize(data.back()->qpos[0]);
  }
  per_run_counters(state);
}

BENCHMARK(BM_Sweep)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(8.0);
BENCHMARK(BM_BarePhysics)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(8.0);
BENCHMARK(BM_ReplayPhysics)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(8.0);

}  // namespace
}  // namespace skidpad

int main(int argc, char** argv) {
  if (const char* before = std::getenv("SKIDPAD_BEFORE")) {
    static const std::string binary = before;
    benchmark::RegisterBenchmark("BM_SweepBefore", [](benchmark::State& s) {
      skidpad::sweep(s, binary);
    })->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(8.0);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::filesystem::remove_all(skidpad::bench_dir());
}
