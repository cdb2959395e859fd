#include "skidpad/render/replay.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "render_support.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"
#include "skidpad/render/frame_recorder.hpp"
#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr double te = 0.01;  // controller period [s]

// A MuJoCo run logged as run.cpp logs it (the columns frames use) and recorded live, as the
// run loop does it: the recorder observes every step, then gets each logged sample.
struct LiveRun {
  RobotParams robot;
  ReferenceTrajectory reference{ReferenceSpec{}, robot, 1.0, te};
  MujocoPlant plant{MujocoConfig{}, robot, BodyState{}, te};
  RunLog log{{}};

  explicit LiveRun(const fs::path& dir) {
    std::vector<std::string> columns = {"t_s",     "x_m",     "y_m",          "theta_rad",
                                        "x_ref_m", "y_ref_m", "theta_err_rad"};
    for (const auto& c : plant.extra_columns()) columns.push_back(c);
    log = RunLog(columns);
    const LogFrames frames(columns, "velocity");
    std::ostringstream out;
    FrameRecorder recorder(plant.model(), test::small_config(dir),
                           make_decor(reference, MujocoConfig{}), 1.0, out);
    plant.set_step_observer(recorder.observer());
    recorder.observe(plant.model(), plant.data());
    const Command command{CommandLevel::velocity, {1.0, -0.4}};
    std::vector<double> row, extra;
    for (std::size_t k = 0; k < reference.samples().size(); ++k) {
      const ReferenceSample& ref = reference.samples()[k];
      const BodyState body = plant.truth();
      row = {ref.t, body.p_WM.x(), body.p_WM.y(), body.theta, ref.p_WMr.x(), ref.p_WMr.y(),
             body.theta - ref.theta_r};
      extra.clear();
      plant.extra_values(extra);
      row.insert(row.end(), extra.begin(), extra.end());
      log.append(row);
      recorder.set_info(frames.info(log.row(log.rows() - 1)));
      if (k + 1 < reference.samples().size()) plant.advance(command, te);
    }
    recorder.finish();
  }
};

TEST(RenderLog, ReRenderingTheLogGivesTheLiveFrames) {
  const ScratchDir dir;
  const LiveRun run(dir.path() / "live");
  run.log.write_csv(dir.path() / "log.csv");
  const RunLog log = RunLog::read_csv(dir.path() / "log.csv");
  std::ostringstream out;
  const std::size_t n = render_log(run.plant.model(), log, "velocity",
                                   test::small_config(dir.path() / "replay"),
                                   make_decor(run.reference, MujocoConfig{}), out);
  EXPECT_EQ(n, 11u) << "t = 0, 0.1, ..., 1 s";
  const auto live = test::frames(dir.path() / "live"), replay = test::frames(dir.path() / "replay");
  ASSERT_EQ(live.size(), 11u);
  ASSERT_EQ(replay.size(), live.size());
  for (std::size_t k = 0; k < live.size(); ++k) {
    EXPECT_EQ(read_png(replay[k]).rgb, read_png(live[k]).rgb) << live[k].filename();
  }
}

TEST(RenderLog, LogWithoutQposIsRefused) {
  const ScratchDir dir;
  const ModelPtr m = test::unicycle_model();
  RunLog log({"t_s", "x_m", "y_m"});
  log.append({0.0, 0.0, 0.0});
  try {
    render_log(m.get(), log, "twisting", test::small_config(dir.path()), SceneDecor{});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has 0 qpos columns, the model needs 9"),
              std::string::npos)
        << e.what();
  }
}

TEST(LogFrames, ReadsTheOverlayValuesAndMarksMissingOnes) {
  RunLog log({"t_s", "x_m", "y_m", "x_err_m", "mu_left", "qpos_0", "qpos_1"});
  log.append({0.5, 1.0, 2.0, 0.01, 0.3, 7.0, 8.0});
  const LogFrames frames(log.columns(), "twisting");
  const FrameInfo f = frames.info(log.row(0));
  EXPECT_EQ(f.t, 0.5);
  EXPECT_EQ(f.p_WM, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(f.overlay.controller, "twisting");
  EXPECT_EQ(f.overlay.x_err, 0.01);
  EXPECT_EQ(f.overlay.mu_left, 0.3);
  EXPECT_TRUE(std::isnan(f.overlay.mu_right));
  EXPECT_TRUE(std::isnan(f.overlay.slip));
  ASSERT_EQ(frames.nq(), 2);
  mjtNum qpos[2];
  frames.qpos(log.row(0), qpos);
  EXPECT_EQ(qpos[0], 7.0);
  EXPECT_EQ(qpos[1], 8.0);
}

}  // namespace
}  // namespace skidpad
