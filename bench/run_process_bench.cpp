// A whole `skidpad run` process (start, model, closed loop, log.csv streamed, metrics,
// figure.dat, figure.gp and figure.png) of scenarios/paper-circle.toml on the MuJoCo plant,
// against bare mj_step on the same compiled model for the same steps (the 0.5 s rest and
// the run): BM_BarePhysics rolls the robot under a constant torque, BM_ReplayPhysics replays
// the run's own controls (run_replay.hpp: the run's states, so its solver work). Counters:
// peak_rss_MB, the child's peak resident memory, so runs of different durations give the
// memory ratio. Set SKIDPAD_BEFORE to another skidpad binary to measure it beside this one
// (BM_RunProcessBefore). BM_RenderedRun: the same with --render at 320x240, 30 fps, for the
// rendered memory ratio.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "run_replay.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;

const std::string scenario = std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml";

void run_process(benchmark::State& state, const std::string& binary, bool render) {
  const int duration = static_cast<int>(state.range(0));
  const fs::path out = fs::temp_directory_path() / ("skidpad_run_bench_" + std::to_string(::getpid()));
  std::vector<std::string> args = {binary, "run", scenario, "--plant", "mujoco", "--set",
                                   "simulation.duration=" + std::to_string(duration), "--out",
                                   (out / "run").string()};
  if (render)
    args.insert(args.end(), {"--render", "--width", "320", "--height", "240", "--fps", "30",
                             "--render-dir", (out / "frames").string()});
  double rss = 0.0;
  for (auto _ : state) {
    rss = bench::run_child(args);
    if (rss < 0.0) state.SkipWithError("skidpad run failed");
  }
  fs::remove_all(out);
  state.counters["peak_rss_MB"] = rss;
  state.counters["sim_s"] = duration;
}

void BM_RunProcess(benchmark::State& state) { run_process(state, SKIDPAD_BINARY, false); }

void BM_RenderedRun(benchmark::State& state) { run_process(state, SKIDPAD_BINARY, true); }

void BM_BarePhysics(benchmark::State& state) {
  const Scenario s = load_scenario(scenario, {"simulation.plant=\"mujoco\""});
  const MujocoPlant plant(s.mujoco, s.robot, s.initial, s.controller.te);
  ModelPtr m(mj_copyModel(nullptr, plant.model()));
  DataPtr d = make_data(m.get());
  // The rest (0.5 s) and the run, at the model's time step.
  const long steps = std::lround((0.5 + static_cast<double>(state.range(0))) / m->opt.timestep);
  for (auto _ : state) {
    mj_copyData(d.get(), m.get(), plant.data());
    d->ctrl[0] = d->ctrl[1] = 0.03;  // about the damping compensation at 1 m/s [N m]
    for (long i = 0; i < steps; ++i) mj_step(m.get(), d.get());
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_ReplayPhysics(benchmark::State& state) {
  bench::RunReplay replay(load_scenario(
      scenario, {"simulation.plant=\"mujoco\"",
                 "simulation.duration=" + std::to_string(state.range(0))}));
  DataPtr d = make_data(replay.model());
  for (auto _ : state) {
    replay.replay(d.get());
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  state.counters["steps"] = static_cast<double>(replay.steps());
}

BENCHMARK(BM_RunProcess)->Arg(60)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_BarePhysics)->Arg(60)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReplayPhysics)->Arg(60)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_RenderedRun)->Arg(12)->Arg(120)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace skidpad

int main(int argc, char** argv) {
  if (const char* before = std::getenv("SKIDPAD_BEFORE")) {
    static const std::string binary = before;
    benchmark::RegisterBenchmark("BM_RunProcessBefore", [](benchmark::State& s) {
      skidpad::run_process(s, binary, false);
    })->Arg(60)->Arg(600)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
