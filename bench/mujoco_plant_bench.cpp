// The MuJoCo plant advanced for 10 simulated seconds under a constant command, against a
// bare loop of mj_step on the same compiled model for the same simulated time. The ratio
// of the two is what the plant adds to the physics: sensors, torque mapping, friction map,
// estimator, contact forces. BM_PlantAdvance/1 and /2 run the lab and field sensors with the
// EKF: their excess over BM_PlantAdvance/0 (the oracle) is the cost of sensors and EKF.
// BM_ReplayPlantAdvance is mj_step alone replaying the oracle plant's own controls and
// friction map (run_replay.hpp: its states, so its solver work; the lab and field plants'
// states differ from them by what their estimates get wrong).
// BM_MujocoCircleRun is the whole closed loop of `skidpad run
// scenarios/paper-circle.toml --plant mujoco` for the same 10 s (controller, reference,
// logging; no file output), BM_MujocoCircleRunCascadeTraction the same with the cascade
// tracker and its traction control; BM_ReplayCircleRun is mj_step alone replaying that run's
// own controls (run_replay.hpp: the run's states, so its solver work; the rest is cached in
// the closed loop after its first run, so not replayed). "sim_s" counts simulated seconds:
// as a rate, the real-time factor.

#include <benchmark/benchmark.h>

#include <string>

#include "loop_main.hpp"
#include "run_replay.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"

namespace skidpad {
namespace {

constexpr double te = 0.01;         // controller period [s]
constexpr double sim_time = 10.0;   // simulated per iteration [s]
constexpr int samples = 1000;       // sim_time / te

// On the paper's circle: 1 m/s, v_theta = 0.1 m/s, on an ice disc part of the way.
MujocoConfig config() {
  MujocoConfig c;
  FrictionPatch ice;
  ice.shape = PatchShape::disc, ice.x = 0.0, ice.y = 4.0, ice.radius = 1.0, ice.mu = 0.1;
  c.patches = {ice};
  return c;
}

BodyState start() {
  BodyState s;
  s.v_y = 1.0, s.v_theta = 0.1;
  return s;
}

// The timed loops, out of line so that callgrind can count their instructions alone (main).
[[gnu::noinline]] void plant_loop(MujocoPlant& plant, std::vector<double>& extra) {
  const Command hold{CommandLevel::jerk, {0.0, 0.0}};
  for (int k = 0; k < samples; ++k) {
    benchmark::DoNotOptimize(plant.measure());
    plant.advance(hold, te);
    extra.clear();
    plant.extra_values(extra);
  }
}

[[gnu::noinline]] void bare_loop(const mjModel* m, mjData* d, int steps) {
  for (int i = 0; i < steps; ++i) mj_step(m, d);
}

[[gnu::noinline]] void replay_loop(bench::RunReplay& replay, mjData* d) {
  replay.replay(d, false);
  benchmark::DoNotOptimize(d->qpos[0]);
}

// The plant with the oracle's ideal sensors (0), or the lab (1) or field (2) sensors and the
// EKF: the difference to the oracle's time is what the sensors and the EKF cost.
void BM_PlantAdvance(benchmark::State& state) {
  const SensorProfile profile = static_cast<SensorProfile>(state.range(0));
  state.SetLabel(profile_name(profile));
  for (auto _ : state) {
    state.PauseTiming();
    MujocoPlant plant(config(), RobotParams{}, start(), te, sensor_profile(profile));
    std::vector<double> extra;
    state.ResumeTiming();
    plant_loop(plant, extra);
    benchmark::DoNotOptimize(extra.data());
  }
  state.counters["sim_s"] = benchmark::Counter(sim_time, benchmark::Counter::kIsIterationInvariantRate);
}

// The oracle plant's steps of BM_PlantAdvance/0, recorded for replay.
bench::RunReplay oracle_replay() {
  MujocoPlant plant(config(), RobotParams{}, start(), te);
  std::vector<double> extra;
  return bench::RunReplay(plant, [&] { plant_loop(plant, extra); });
}

void BM_ReplayPlantAdvance(benchmark::State& state) {
  bench::RunReplay replay = oracle_replay();
  DataPtr d = make_data(replay.model());
  for (auto _ : state) replay_loop(replay, d.get());
  state.counters["sim_s"] = benchmark::Counter(sim_time, benchmark::Counter::kIsIterationInvariantRate);
}

// Bare mj_step on a copy of the plant's compiled model from its start, under a constant
// torque: about the damping compensation at 1 m/s [N m].
struct Bare {
  const MujocoPlant plant{config(), RobotParams{}, start(), te};
  const ModelPtr m{mj_copyModel(nullptr, plant.model())};
  const DataPtr d = make_data(m.get());
  const int steps = static_cast<int>(sim_time / m->opt.timestep + 0.5);

  void reset() const {
    mj_copyData(d.get(), m.get(), plant.data());
    d->ctrl[0] = d->ctrl[1] = 0.03;
  }
  void run() const { bare_loop(m.get(), d.get(), steps); }
};

void BM_BareMjStep(benchmark::State& state) {
  const Bare bare;
  for (auto _ : state) {
    state.PauseTiming();
    bare.reset();
    state.ResumeTiming();
    bare.run();
    benchmark::DoNotOptimize(bare.d->qpos[0]);
  }
  state.counters["sim_s"] = benchmark::Counter(sim_time, benchmark::Counter::kIsIterationInvariantRate);
}

Scenario circle(const char* type) {
  return load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml",
                       {"simulation.plant=\"mujoco\"", "simulation.duration=10", type});
}

// The closed loop with the law given as "controller.type=..." (twisting: the paper's).
[[gnu::noinline]] void circle_loop(const Scenario& s) {
  RunResult r = simulate(s);
  benchmark::DoNotOptimize(r.log.rows());
}

void circle_run(benchmark::State& state, const char* type) {
  const Scenario s = circle(type);
  for (auto _ : state) circle_loop(s);
  state.counters["sim_s"] = benchmark::Counter(sim_time, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MujocoCircleRun(benchmark::State& state) { circle_run(state, "controller.type=\"twisting\""); }
// The cascade tracker with traction control on (its default): the cost of both over twisting.
void BM_MujocoCircleRunCascadeTraction(benchmark::State& state) {
  circle_run(state, "controller.type=\"cascade\"");
}

void BM_ReplayCircleRun(benchmark::State& state) {
  bench::RunReplay replay(circle("controller.type=\"twisting\""));
  DataPtr d = make_data(replay.model());
  for (auto _ : state) replay_loop(replay, d.get());
  state.counters["sim_s"] = benchmark::Counter(sim_time, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_MujocoCircleRun)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);
BENCHMARK(BM_MujocoCircleRunCascadeTraction)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);
BENCHMARK(BM_PlantAdvance)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);
BENCHMARK(BM_ReplayPlantAdvance)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);
BENCHMARK(BM_BareMjStep)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);
BENCHMARK(BM_ReplayCircleRun)->Unit(benchmark::kMillisecond)->MinWarmUpTime(0.2);

// One timed loop, once: `bare` (BM_BareMjStep's), a profile's (BM_PlantAdvance's), `circle`
// (BM_MujocoCircleRun's, after a first run that caches the rest) or `replay-circle`
// (BM_ReplayCircleRun's) or `replay-oracle` (BM_ReplayPlantAdvance's).
int run_once(const std::string& which) {
  if (which == "circle") {
    const Scenario s = circle("controller.type=\"twisting\"");
    simulate(s);
    circle_loop(s);
    return 0;
  }
  if (which == "replay-circle" || which == "replay-oracle") {
    bench::RunReplay replay = which == "replay-oracle"
                                  ? oracle_replay()
                                  : bench::RunReplay(circle("controller.type=\"twisting\""));
    DataPtr d = make_data(replay.model());
    replay_loop(replay, d.get());
    return 0;
  }
  if (which == "bare") {
    const Bare bare;
    bare.reset();
    bare.run();
    return 0;
  }
  MujocoPlant plant(config(), RobotParams{}, start(), te, sensor_profile(parse_sensor_profile(which)));
  std::vector<double> extra;
  plant_loop(plant, extra);
  return 0;
}

}  // namespace
}  // namespace skidpad

// `mujoco_plant_bench --loop=bare|oracle|lab|field|circle|replay-circle|replay-oracle` runs
// that loop once; its instruction count, which the machine's load does not move, is the
// "summary:" line of the callgrind.out.* of `valgrind --tool=callgrind --collect-atstart=no
// --toggle-collect='*_loop*' <this> --loop=lab` (for replay-oracle, whose recording runs
// plant_loop, --toggle-collect='*replay_loop*').
int main(int argc, char** argv) {
  return skidpad::bench::loop_main(argc, argv, "mujoco_plant_bench", skidpad::run_once);
}
