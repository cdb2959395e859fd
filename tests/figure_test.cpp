// The figure drawn from decimated data against the same figure drawn from every sample of
// the log: a chattering MuJoCo run whose w~ and torque panels are filled by switching.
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

// Draws `log` into dir/<name>.png from data decimated into `bins` time columns.
Image draw(const RunLog& log, double duration, int bins, const std::filesystem::path& dir,
           const std::string& name) {
  FigureData data(dir / (name + ".dat"), duration, bins);
  log.replay(data);
  data.close();
  std::ofstream(dir / (name + ".gp")) << data.script("test", name + ".dat", name + ".png");
  EXPECT_TRUE(run_gnuplot(dir, name + ".gp"));
  return read_png(dir / (name + ".png"));
}

TEST(FigureData, DecimatedFigureLooksLikeTheFullOne) {
  const test::ScratchDir dir;
  const Scenario s = load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml",
                                   {"simulation.plant=\"mujoco\"", "simulation.duration=30"});
  const RunResult run = simulate(s);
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
  // Measured: 0.7 % of the pixels differ at all (anti-aliasing at the curves' edges), 0.06 %
  // by more than a quarter of the range.
  EXPECT_LT(strong / pixels, 0.005);
  EXPECT_LT(differ / pixels, 0.05);
}

}  // namespace
}  // namespace skidpad
