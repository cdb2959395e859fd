#include "skidpad/render/run_recorder.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "render_support.hpp"
#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

Scenario mujoco_scenario() {
  Scenario s;
  s.name = "render";
  s.simulation.plant = PlantKind::mujoco;
  s.simulation.duration = 1.0;
  s.initial.p_WM = {-0.3, 0.1};
  s.initial.theta = -0.2;
  s.initial.v_y = 1.0;
  FrictionPatch ice;
  ice.x = 0.0, ice.y = 0.8, ice.length = 0.6, ice.width = 2.0, ice.mu = 0.1;
  s.mujoco.patches = {ice};
  s.validate();
  return s;
}

TEST(RunRecorder, RecordsASimulatedRunAndItsLogRendersTheSame) {
  const ScratchDir dir;
  const Scenario scenario = mujoco_scenario();
  std::ostringstream log;
  RunRecorder recorder(scenario, test::small_config(dir.path() / "live"), log);
  RunLog run_log;
  LogTee sinks{&run_log, &recorder};
  const RunOutcome run = simulate(scenario, sinks, recorder.hooks());
  recorder.finish();
  ASSERT_EQ(run.status, RunStatus::ok) << run.failure;
  EXPECT_EQ(recorder.frames(), 11u) << "t = 0, 0.1, ..., 1 s";

  run_log.write_csv(dir.path() / "log.csv");
  const std::size_t n =
      render_run_log(scenario, dir.path() / "log.csv", test::small_config(dir.path() / "again"), log);
  EXPECT_EQ(n, 11u);
  const auto live = test::frames(dir.path() / "live"), again = test::frames(dir.path() / "again");
  ASSERT_EQ(live.size(), 11u);
  ASSERT_EQ(again.size(), live.size());
  for (std::size_t k = 0; k < live.size(); ++k) {
    EXPECT_EQ(read_png(again[k]).rgb, read_png(live[k]).rgb) << live[k].filename();
  }
}

TEST(RunRecorder, NeedsTheMujocoPlant) {
  Scenario scenario = mujoco_scenario();
  scenario.simulation.plant = PlantKind::paper;
  EXPECT_THROW(RunRecorder(scenario, RenderConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace skidpad
