// The sweep's figures: the charts skidpad draws hold the data and marks and decode (libpng)
// at their sizes; the gnuplot scripts carry the same, and real gnuplot draws them.
#include "skidpad/study/sweep_plot.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "skidpad/app/figure.hpp"
#include "skidpad/render/png_io.hpp"

namespace {

using namespace skidpad;
namespace fs = std::filesystem;

std::vector<SweepSeries> two_series() {
  SweepSeries a{"twisting",
                {0.05, 0.1625, 0.2},
                {false, true, true},
                {3.5, 0.004, 0.002},
                {2.0, 0.01, 0.01},
                {1.9, 0.006, 0.001},
                0.1625,
                0.1037};
  SweepSeries b{"qc3, robot.m=40",    {0.05, 0.2},           {false, true}, {std::nullopt, 0.003},
                {std::nullopt, 0.02}, {std::nullopt, 0.002}, 0.2,           0.1037};
  return {a, b};
}

TEST(SweepPlot, ErrorScriptHoldsTheDataTheMarksAndALogScale) {
  const std::string gp = sweep_figure_script(two_series(), 0.05, "sweep.png");
  EXPECT_NE(gp.find("set output 'sweep.png'"), std::string::npos);
  EXPECT_NE(gp.find("set logscale y"), std::string::npos);
  EXPECT_NE(gp.find("$s0 << EOD\n0.05 3.5 2 1.9 6\n0.1625 0.004 0.01 0.006 7\n"), std::string::npos)
      << gp;
  EXPECT_NE(gp.find("$s1 << EOD\n0.05 NaN NaN NaN 6\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set arrow from 0.1625, graph 0 to 0.1625, graph 1 nohead dt 2"),
            std::string::npos);
  EXPECT_NE(gp.find("'mu* 0.1625'"), std::string::npos);
  EXPECT_NE(gp.find("'mu_req 0.1037'"), std::string::npos);
  EXPECT_EQ(gp.find("mu_req 0.1037", gp.find("mu_req 0.1037") + 1), std::string::npos)
      << "one mark for a mu_req the series share";
  EXPECT_NE(gp.find("first 0.05 to graph 1, first 0.05"), std::string::npos);  // tol
  EXPECT_NE(gp.find("title 'qc3, robot.m=40'"), std::string::npos);
}

TEST(SweepPlot, SlipScriptHasTwoPanels) {
  const std::string gp = slip_figure_script(two_series(), "slip.png");
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos);
  EXPECT_NE(gp.find("$s0 using 1:3:5"), std::string::npos);
  EXPECT_NE(gp.find("$s0 using 1:4:5"), std::string::npos);
}

TEST(SweepPlot, ErrorChartHoldsTheDataTheMarksAndALogScale) {
  const Chart c = sweep_figure_chart(two_series(), 0.05);
  ASSERT_EQ(c.panels.size(), 1u);
  const Panel& p = c.panels[0];
  EXPECT_TRUE(p.log_y);
  ASSERT_EQ(p.series.size(), 2u);
  EXPECT_EQ(p.series[0].y, (std::vector<double>{3.5, 0.004, 0.002}));
  EXPECT_EQ(p.series[0].hollow, (std::vector<bool>{true, false, false}));  // open: not ok
  EXPECT_TRUE(std::isnan(p.series[1].y[0]));                               // absent
  EXPECT_EQ(p.series[1].title, "qc3, robot.m=40");
  // One mu_req mark for the value both share, a dashed mu* each in its series' colour, tol.
  std::vector<std::string> labels;
  for (const Rule& r : p.rules) labels.push_back(r.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"mu_req 0.1037", "mu* 0.1625", "mu* 0.2", "tol 0.05 m"}));
  EXPECT_TRUE(p.rules[1].dashed);
  EXPECT_EQ(p.rules[2].colour.g, line_colour(1).g);
  EXPECT_FALSE(p.rules[3].vertical);
}

TEST(SweepPlot, SkidpadDrawsBothFigures) {
  const fs::path dir = fs::temp_directory_path() / ("skidpad_chart_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_TRUE(write_chart_png(dir / "sweep.png", sweep_figure_chart(two_series(), 0.05)));
  ASSERT_TRUE(write_chart_png(dir / "slip.png", slip_figure_chart(two_series())));
  const Image sweep = read_png(dir / "sweep.png"), slip = read_png(dir / "slip.png");
  EXPECT_EQ(sweep.width, 1000);
  EXPECT_EQ(sweep.height, 650);
  EXPECT_EQ(slip.width, 1400);
  EXPECT_EQ(slip.height, 550);
  // The failing twisting run at mu 0.05 (3.5 m) is drawn high on the log scale and the passing
  // ones low: purple ink in the top and the bottom fifth of the figure.
  const auto purple_rows = [&](int from, int to) {
    int n = 0;
    for (int y = from; y < to; ++y)
      for (int x = 0; x < sweep.width; ++x) {
        const unsigned char* q = sweep.row(y) + 3 * x;
        n += q[0] > 100 && q[1] < 60 && q[2] > 150;
      }
    return n;
  };
  EXPECT_GT(purple_rows(40, 170), 10);
  EXPECT_GT(purple_rows(480, 610), 10);
  fs::remove_all(dir);
}

TEST(SweepPlot, GnuplotDrawsBothFigures) {
  const fs::path dir = fs::temp_directory_path() / ("skidpad_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.gp") << sweep_figure_script(two_series(), 0.05, "sweep.png");
  std::ofstream(dir / "slip.gp") << slip_figure_script(two_series(), "slip.png");
  ASSERT_TRUE(run_gnuplot(dir, "sweep.gp"));
  ASSERT_TRUE(run_gnuplot(dir, "slip.gp"));
  const Image sweep = read_png(dir / "sweep.png"), slip = read_png(dir / "slip.png");
  EXPECT_EQ(sweep.width, 1000);
  EXPECT_EQ(sweep.height, 650);
  EXPECT_EQ(slip.width, 1400);
  // Not blank: a good share of the pixels are not white.
  const auto dark =
      std::count_if(sweep.rgb.begin(), sweep.rgb.end(), [](unsigned char c) { return c < 128; });
  EXPECT_GT(dark, 3000);
  fs::remove_all(dir);
}

}  // namespace
