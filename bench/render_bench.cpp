// Off-screen rendering of models/unicycle.xml driving a 5 m circle, in batches of 30 frames.
// Full: Renderer (scene, path, trail, patches, marker, overlay, read pixels, flip) and one
// FrameWriter (PNG encoding and writing on its own thread) for the whole run, as in a long
// render: its bounded queue makes the rate the slower of the two.
// Render: the Renderer alone (what the decor and the overlay cost, no PNG).
// Bare: mjv_updateScene + mjr_render + mjr_readPixels with the same model, size, camera
// and quality. All at fast quality; "frames" as a rate is frames per second of wall time.
// The goal: Full at >= 95 % of Bare's rate at 640x480 and >= 90 % at 1280x720 on 2 cores.
// Run with --benchmark_repetitions=8 --benchmark_enable_random_interleaving=true and take
// the median of the rounds' ratios. Instruction counts, which load does not move: --loop
// (main).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "loop_main.hpp"
#include "skidpad/core/frames.hpp"
#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/frame_writer.hpp"
#include "skidpad/render/png_io.hpp"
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

// mjv_updateScene + mjr_render + mjr_readPixels, as the Renderer would without its decor.
struct Bare {
  GlContext context;
  mjvScene scn;
  mjvOption option;
  mjvCamera camera;

  Bare(const mjModel* m, const RenderConfig& c)
      : context(m, c.width, c.height, 0, mjFONTSCALE_150) {
    mjv_defaultScene(&scn);
    mjv_makeScene(m, &scn, 1000);
    scn.flags[mjRND_SHADOW] = 0;
    scn.flags[mjRND_REFLECTION] = 0;
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    camera.distance = 4.0;  // as the follow camera
    camera.elevation = -25.0;
  }
  ~Bare() { mjv_freeScene(&scn); }
  Bare(const Bare&) = delete;
  Bare& operator=(const Bare&) = delete;

  void render(const mjModel* m, mjData* d, const FrameInfo& info, Image& image) {
    camera.lookat[0] = info.p_WM.x();
    camera.lookat[1] = info.p_WM.y();
    camera.lookat[2] = 0.3;
    camera.azimuth = info.theta * 180.0 / 3.141592653589793 + 115.0;
    mjv_updateScene(m, d, &option, nullptr, &camera, mjCAT_ALL, &scn);
    mjr_render(context.viewport(), &scn, context.con());
    context.read_pixels(image);
  }
};

// The timed loops (a batch of frames each), out of line so that callgrind can count their
// instructions alone (main).
[[gnu::noinline]] void bare_loop(Bare& bare, Scene& scene, Image& image) {
  for (int k = 0; k < batch; ++k) {
    const FrameInfo info = scene.next();
    bare.render(scene.m.get(), scene.d.get(), info, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}

[[gnu::noinline]] void render_loop(Renderer& renderer, Scene& scene, Image& image) {
  for (int k = 0; k < batch; ++k) {
    renderer.render(scene.d.get(), scene.next(), image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}

[[gnu::noinline]] void encode_loop(const std::vector<Image>& frames,
                                   std::vector<unsigned char>& png) {
  for (const Image& frame : frames) {
    encode_png(frame, png);
    benchmark::DoNotOptimize(png.data());
  }
}

void BM_Bare(benchmark::State& state) {
  Scene scene;
  Bare bare(scene.m.get(), config(state));
  Image image;
  for (auto _ : state) bare_loop(bare, scene, image);
  state.counters["frames"] =
      benchmark::Counter(batch, benchmark::Counter::kIsIterationInvariantRate);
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
  for (auto _ : state) render_loop(renderer, scene, image);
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

// One timed loop, once, after a batch that warms llvmpipe up (its shaders are compiled on
// first use): `bare/W/H` (BM_Bare's), `render/W/H` (BM_Render's) or `encode/W/H` (the PNG
// encoding that BM_Full's writer thread does, here on the calling thread, of a batch the
// Renderer drew).
int run_once(const std::string& which) {
  RenderConfig c;
  char name[16] = {};
  if (std::sscanf(which.c_str(), "%15[a-z]/%d/%d", name, &c.width, &c.height) != 3)
    throw std::invalid_argument("not <loop>/<width>/<height>: " + which);
  const std::string loop = name;
  Scene scene;
  Image image;
  if (loop == "bare") {
    Bare bare(scene.m.get(), c);
    for (int k = 0; k < batch; ++k) bare.render(scene.m.get(), scene.d.get(), scene.next(), image);
    bare_loop(bare, scene, image);
    return 0;
  }
  if (loop != "render" && loop != "encode") throw std::invalid_argument("no loop " + loop);
  Renderer renderer(scene.m.get(), c, scene.decor());
  std::vector<Image> frames;
  for (int k = 0; k < batch; ++k) {
    renderer.render(scene.d.get(), scene.next(), image);
    frames.push_back(image);
  }
  if (loop == "render") {
    render_loop(renderer, scene, image);
  } else {
    std::vector<unsigned char> png;
    encode_loop(frames, png);
  }
  return 0;
}

}  // namespace
}  // namespace skidpad

// `render_bench --loop=bare|render|encode/<width>/<height>` runs that loop once (a batch of
// 30 frames); its instruction count, which the machine's load does not move, is the
// "summary:" line of the callgrind.out.* of `LP_NUM_THREADS=0 valgrind --tool=callgrind
// --collect-atstart=no --toggle-collect='*_loop*' <this> --loop=render/640/480`
// (LP_NUM_THREADS=0: llvmpipe rasterizes on the calling thread, so it is counted).
int main(int argc, char** argv) {
  return skidpad::bench::loop_main(argc, argv, "render_bench", skidpad::run_once);
}
