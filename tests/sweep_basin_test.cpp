// Basin maps from a sweep's rows: a panel per controller and friction (and further key), a
// cell per start, shares of converging starts; and the figure script that draws them.
#include "skidpad/study/sweep_basin.hpp"

#include <gtest/gtest.h>

#include "skidpad/study/sweep_plot.hpp"

namespace skidpad {
namespace {

// Two controllers, two frictions, 3 x 2 starts: 24 points.
SweepGrid grid() {
  return SweepGrid({0.3, 0.8}, {{"controller.type", {"twisting", "kanayama"}},
                                {"initial.theta", {"-0.5", "0", "0.5"}},
                                {"initial.x", {"-1", "1"}}});
}

// Every point's row; ok where the start's theta index is even, or for kanayama at mu 0.8.
std::vector<SweepRow> rows(const SweepGrid& g) {
  std::vector<SweepRow> out;
  for (std::size_t p = 0; p < g.size(); ++p) {
    SweepRow r;
    r.group = g.group_of(p);
    r.point = p;
    r.mu = g.mu_of(p);
    const std::vector<std::size_t> at = g.indices(r.group);
    r.controller = g.values(r.group)[0];
    const bool ok = at[1] % 2 == 0 || (at[0] == 1 && *r.mu == 0.8);
    r.status = ok ? Status::ok : Status::lost_tracking;
    if (ok) r.convergence_time = 1.0 + static_cast<double>(at[1]);
    out.push_back(r);
  }
  SweepRow refine = out.front();  // bisection rows are not starts
  refine.refine = true;
  out.push_back(refine);
  return out;
}

TEST(SweepBasin, PanelsAControllerAndFrictionCellsAStart) {
  const SweepGrid g = grid();
  ASSERT_TRUE(has_basin(g));
  EXPECT_FALSE(has_basin(SweepGrid({0.5}, {{"controller.type", {"qc3"}}, {"robot.m", {"30"}}})));
  const Basin b = make_basin(g, rows(g));
  EXPECT_EQ(b.x.key, "initial.theta");
  EXPECT_EQ(b.y.key, "initial.x");
  EXPECT_EQ(b.columns, 2u);
  ASSERT_EQ(b.panels.size(), 4u);
  const char* titles[] = {"twisting, mu=0.3: 4/6 converge", "kanayama, mu=0.3: 4/6 converge",
                          "twisting, mu=0.8: 4/6 converge", "kanayama, mu=0.8: 6/6 converge"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b.panels[i].title(), titles[i]);
    EXPECT_EQ(b.panels[i].cells.size(), 6u);
  }
  const nlohmann::ordered_json j = basin_json(b);
  EXPECT_EQ(j["controllers"][0]["controller"], "twisting");
  EXPECT_EQ(j["controllers"][0]["converging"], 8u);
  EXPECT_EQ(j["controllers"][1]["starts"], 12u);
  EXPECT_DOUBLE_EQ(j["controllers"][1]["share"].get<double>(), 10.0 / 12.0);
  EXPECT_EQ(j["panels"][3]["mu"], 0.8);
  EXPECT_NE(basin_summary(b).find("kanayama"), std::string::npos);
}

TEST(SweepBasin, FigureTicksTheValuesAsGivenAndShadesConvergence) {
  const SweepGrid g = grid();
  const std::string gp = basin_figure_script(make_basin(g, rows(g)), "basin.png");
  EXPECT_NE(gp.find("set output 'basin.png'"), std::string::npos);
  EXPECT_NE(gp.find("set multiplot layout 2,2"), std::string::npos);
  EXPECT_NE(gp.find("set xtics ('-0.5' 0, '0' 1, '0.5' 2)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set cbrange [0:3]"), std::string::npos) << gp;  // the slowest: 1 + 2 s
  EXPECT_NE(gp.find("$ok3 << EOD\n0 0 1\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'lost_tracking'"), std::string::npos);
  // kanayama at mu 0.8 has no failing start: no empty datablock is plotted.
  EXPECT_EQ(gp.find("$not3 using"), std::string::npos);
}

TEST(SweepBasin, ChartHasACellPerStartColouredByStatus) {
  const SweepGrid g = grid();
  const Basin b = make_basin(g, rows(g));
  const Chart c = basin_figure_chart(b);
  EXPECT_EQ(c.columns, 2);
  ASSERT_EQ(c.panels.size(), b.panels.size());
  for (std::size_t i = 0; i < b.panels.size(); ++i) {
    const Panel& p = c.panels[i];
    EXPECT_EQ(p.cells.size(), b.panels[i].cells.size());
    ASSERT_TRUE(p.colour_bar.has_value());
    EXPECT_DOUBLE_EQ(p.colour_bar->hi, 3.0);  // the slowest: 1 + 2 s
    EXPECT_EQ(p.swatches.size(), 5u);
    EXPECT_EQ(p.x_ticks.size(), 3u);
    EXPECT_EQ(p.x_ticks[0].label, "-0.5");
    for (std::size_t k = 0; k < p.cells.size(); ++k) {
      const BasinCell& cell = b.panels[i].cells[k];
      EXPECT_DOUBLE_EQ(p.cells[k].x0, cell.x - 0.5);
      // ok cells are green (g the largest channel); lost_tracking's is orange (#e69f00).
      const Rgb rgb = p.cells[k].colour;
      if (cell.status == Status::ok) {
        EXPECT_GT(rgb.g, std::max(rgb.r, rgb.b));
      } else if (cell.status == Status::lost_tracking) {
        EXPECT_EQ(rgb.r, 0xe6);
      }
    }
  }
}

TEST(SweepBasin, LongValuesAreTickedToFourDigitsAndAtMostFiveLabels) {
  // initial.theta=-1.5707963267948966:1.5707963267948966:9 as a user writes pi/2.
  const SweepGrid g({0.8}, {{"controller.type", {"cascade"}},
                            {"initial.theta",
                             {"-1.5707963267948966", "-1.1780972450961724", "-0.7853981633974483",
                              "-0.39269908169872414", "0", "0.39269908169872414",
                              "0.7853981633974483", "1.1780972450961724", "1.5707963267948966"}},
                            {"initial.x", {"-1", "1"}}});
  const std::string gp = basin_figure_script(make_basin(g, rows(g)), "basin.png");
  EXPECT_NE(gp.find("set xtics ('-1.571' 0, '-0.7854' 2, '0' 4, '0.7854' 6, '1.571' 8)"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set ytics ('-1' 0, '1' 1)"), std::string::npos) << gp;
}

}  // namespace
}  // namespace skidpad
