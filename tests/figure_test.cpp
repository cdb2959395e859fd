// The figure drawn from decimated data against the same figure drawn from every sample of
// the log: a chattering MuJoCo run whose w~ and torque panels are filled by switching; the
// gnuplot script drawing the same data; run_gnuplot.
#include "skidpad/app/figure.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "render_support.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/render/png_io.hpp"

namespace skidpad {
namespace {

// Draws `log` into dir/<name>.png from data decimated into `bins` time columns, as a run
// draws figure.png.
Image draw(const RunLog& log, double duration, int bins, const std::filesystem::path& dir,
           const std::string& name) {
  FigureData data(dir / (name + ".dat"), duration, bins);
  log.replay(data);
  data.close();
  EXPECT_TRUE(write_chart_png(dir / (name + ".png"), data.chart("test")));
  return read_png(dir / (name + ".png"));
}

const Scenario& thirty_seconds() {
  static const Scenario s =
      load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml",
                    {"simulation.plant=\"mujoco\"", "simulation.duration=30"});
  return s;
}

TEST(FigureData, DecimatedFigureLooksLikeTheFullOne) {
  const test::ScratchDir dir;
  const RunResult run = simulate(thirty_seconds());
  ASSERT_EQ(run.log.rows(), 3001u);
  // Every sample its own column: the full log.
  const Image full = draw(run.log, 30.0, 30 * 3001, dir.path(), "full");
  const Image decimated = draw(run.log, 30.0, FigureData::default_bins, dir.path(), "decimated");
  ASSERT_EQ(full.width, decimated.width);
  ASSERT_EQ(full.height, decimated.height);
  std::size_t differ = 0, strong = 0;
  for (std::size_t i = 0; i < full.rgb.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(full.rgb[i + c]) - int(decimated.rgb[i + c])));
    differ += d > 0;
    strong += d > 64;
  }
  const double pixels = static_cast<double>(full.rgb.size() / 3);
  std::cout << "pixels differing: " << differ / pixels << " (by more than 64/255: " << strong / pixels
            << ")\n";
  if (const char* keep = std::getenv("SKIDPAD_KEEP_FIGURES")) {
    std::filesystem::copy_file(dir.path() / "full.png", std::filesystem::path(keep) / "full.png",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(dir.path() / "decimated.png", std::filesystem::path(keep) / "decimated.png",
                               std::filesystem::copy_options::overwrite_existing);
  }
  // Measured: 1.6 % of the pixels differ at all (anti-aliasing at the curves' edges),
  // 0.003 % by more than a quarter of the range.
  EXPECT_LT(strong / pixels, 0.005);
  EXPECT_LT(differ / pixels, 0.05);
}

// figure.gp, the user's way to restyle the figure, draws the same data with gnuplot.
TEST(FigureData, TheGnuplotScriptDrawsTheData) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const test::ScratchDir dir;
  Scenario s = thirty_seconds();
  s.simulation.duration = 3.0;
  const RunResult run = simulate(s);
  FigureData data(dir.path() / "figure.dat", 3.0);
  run.log.replay(data);
  data.close();
  std::ofstream(dir.path() / "figure.gp") << data.script("test", "figure.dat", "gnuplot.png");
  ASSERT_TRUE(run_gnuplot(dir.path(), "figure.gp"));
  const Image png = read_png(dir.path() / "gnuplot.png");
  EXPECT_EQ(png.width, 1400);
  EXPECT_EQ(png.height, 3 * 420);  // six panels: the MuJoCo plant's slip and torques too
  EXPECT_EQ(data.chart("test").panels.size(), 6u);
}

// gnuplot draws a script in its directory; a script that fails and a gnuplot not on PATH
// end without a figure.
TEST(RunGnuplot, DrawsAScriptAndFailsWithoutAFigure) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const test::ScratchDir dir;
  std::ofstream(dir.path() / "ok.gp") << "set terminal pngcairo size 200,100\n"
                                         "set output 'ok.png'\nplot x\n";
  std::ofstream(dir.path() / "bad.gp") << "set output 'bad.png'\nplot no_such_function(x)\n";
  EXPECT_TRUE(run_gnuplot(dir.path(), "ok.gp"));
  const Image png = read_png(dir.path() / "ok.png");
  EXPECT_EQ(png.width, 200);
  EXPECT_EQ(png.height, 100);
  EXPECT_FALSE(run_gnuplot(dir.path(), "bad.gp"));
  const std::string path = std::getenv("PATH");
  ::setenv("PATH", dir.path().c_str(), 1);  // no gnuplot there
  EXPECT_FALSE(run_gnuplot(dir.path(), "ok.gp"));
  ::setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace skidpad
