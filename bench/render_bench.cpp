// Off-screen rendering of models/unicycle.xml driving a 5 m circle, in batches of 30 frames.
// Full: Renderer (scene, path, trail, patches, marker, overlay, read pixels, flip) and one
// FrameWriter (PNG encoding and writing on its own thread) for the whole run, as in a long
// render: its bounded queue makes the rate the slower of the two.
// Render: the Renderer alone (what the decor and the overlay cost, no PNG).
// Bare: mjv_updateScene + mjr_render + mjr_readPixels with the same model, size, camera
// and quality. All at fast quality; "frames" as a rate is frames per second of wall time.
// The goal: Full at >= 90 % of Bare's rate on 2 cores. On a shared machine run with
// --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true and compare medians.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "skidpad/core/frames.hpp"
#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/frame_writer.hpp"
#include "skidpad/render/renderer.hpp"

namespace skidpad {
namespace {

constexpr int batch = 30;         // frames an iteration
constexpr double fps = 30.0;      // [1/s]
constexpr double radius = 5.0;    // of the driven circle [m]
constexpr double speed = 1.0;     // along it [m/s]
constexpr double duration = 20.0; // of the reference [s]

struct Scene {
  ModelPtr m = load_model(std::filesystem::path(SKIDPAD_SOURCE_DIR) / "models/unicycle.xml");
  DataPtr d = make_data(m.get());
  RobotParams robot;
  ReferenceTrajectory reference = make_reference(robot);
  int frame = 0;

  static ReferenceTrajectory make_reference(const RobotParams& robot) {
    ReferenceSpec spec;
    spec.v_yr = ConstantProfile{speed};
    spec.v_thetar = ConstantProfile{robot.l * speed / radius};
    return ReferenceTrajectory(spec, robot, duration, 0.01);
  }

  // Puts the robot on the reference at the next frame's time; returns what the frame shows.
  FrameInfo next() {
    const double t = std::fmod(frame++ / fps, duration);  // [s]
    const ReferenceSample ref = reference.at(t);
    const Eigen::Vector2d p_WN = ref.p_WMr - robot.d * e_l(ref.theta_r);
    d->qpos[0] = p_WN.x();
    d->qpos[1] = p_WN.y();
    d->qpos[2] = robot.r;
    d->qpos[3] = std::cos(0.5 * ref.theta_r);
    d->qpos[6] = std::sin(0.5 * ref.theta_r);
    mj_forward(m.get(), d.get());
    FrameInfo info;
    info.t = t;
    info.p_WM = ref.p_WMr;
    info.theta = ref.theta_r;
    info.p_WMr = ref.p_WMr;
    info.overlay.controller = "twisting";
    info.overlay.mu_left = info.overlay.mu_right = 0.8;
    info.overlay.x_err = info.overlay.y_err = info.overlay.theta_err = info.overlay.slip = 0.0;
    return info;
  }

  SceneDecor decor() const {
    FrictionPatch ice;
    ice.shape = PatchShape::disc, ice.x = radius, ice.y = radius, ice.radius = 1.0;
    ice.mu = 0.1;
    MujocoConfig mujoco;
    mujoco.patches = {ice};
    return make_decor(reference, mujoco);
  }
};

RenderConfig config(const benchmark::State& state) {
  RenderConfig c;
  c.width = static_cast<int>(state.range(0));
  c.height = static_cast<int>(state.range(1));
  return c;
}

void BM_Full(benchmark::State& state) {
  Scene scene;
  const RenderConfig c = config(state);
  Renderer renderer(scene.m.get(), c, scene.decor());
  const auto dir = std::filesystem::temp_directory_path() /
                   ("skidpad_render_bench_" + std::to_string(::getpid()));
  std::ostringstream log;
  FrameWriter writer(dir, c.width, c.height, fps, false, log);
  Image image;
  for (auto _ : state) {
    for (int k = 0; k < batch; ++k) {
      renderer.render(scene.d.get(), scene.next(), image);
      writer.push(image);  // waits while the queue is full: the writer's pace
    }
  }
  writer.finish();  // the last queue_capacity frames, outside the timing
  std::filesystem::remove_all(dir);
  state.counters["frames"] =
      benchmark::Counter(batch, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Render(benchmark::State& state) {
  Scene scene;
  Renderer renderer(scene.m.get(), config(state), scene.decor());
  Image image;
  for (auto _ : state) {
    for (int k = 0; k < batch; ++k) {
      renderer.render(scene.d.get(), scene.next(), image);
      benchmark::DoNotOptimize(image.rgb.data());
    }
  }
  state.counters["frames"] =
      benchmark::Counter(batch, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Bare(benchmark::State& state) {
  Scene scene;
  const RenderConfig c = config(state);
  GlContext context(scene.m.get(), c.width, c.height, 0, mjFONTSCALE_150);
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(scene.m.get(), &scn, 1000);
  scn.flags[mjRND_SHADOW] = 0;
  scn.flags[mjRND_REFLECTION] = 0;
  mjvOption option;
  mjv_defaultOption(&option);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.distance = 4.0;  // as the follow camera
  camera.elevation = -25.0;
  Image image;
  for (auto _ : state) {
    for (int k = 0; k < batch; ++k) {
      const FrameInfo info = scene.next();
      camera.lookat[0] = info.p_WM.x();
      camera.lookat[1] = info.p_WM.y();
      camera.lookat[2] = 0.3;
      camera.azimuth = info.theta * 180.0 / 3.141592653589793 + 115.0;
      mjv_updateScene(scene.m.get(), scene.d.get(), &option, nullptr, &camera, mjCAT_ALL,
                      &scn);
      mjr_render(context.viewport(), &scn, context.con());
      context.read_pixels(image);
      benchmark::DoNotOptimize(image.rgb.data());
    }
  }
  mjv_freeScene(&scn);
  state.counters["frames"] =
      benchmark::Counter(batch, benchmark::Counter::kIsIterationInvariantRate);
}

// Wall time gives the rates; "CPU" is the whole process's (llvmpipe's threads, the writer)
// per batch: when Bare already keeps both cores busy, Full can reach at most
// CPU(Bare) / CPU(Full) of its rate.
#define SKIDPAD_RENDER_BENCH(f)                                                    \
  BENCHMARK(f)->Args({640, 480})->Args({1280, 720})->UseRealTime()->MeasureProcessCPUTime() \
      ->Unit(benchmark::kMillisecond)
SKIDPAD_RENDER_BENCH(BM_Bare);
SKIDPAD_RENDER_BENCH(BM_Render);
SKIDPAD_RENDER_BENCH(BM_Full);

}  // namespace
}  // namespace skidpad

BENCHMARK_MAIN();
