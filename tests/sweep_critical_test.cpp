// mu* on the grid, and the bisection that refines it.
#include "skidpad/study/sweep_critical.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace skidpad;

TEST(SweepCritical, GridCriticalIsTheLowestFrictionFromWhichEveryPointPasses) {
  const GridCritical c = grid_critical({{0.4, true}, {0.1, false}, {0.3, true}, {0.2, false}});
  EXPECT_EQ(c.kind, CriticalKind::bracketed);
  EXPECT_EQ(c.lo, 0.2);
  EXPECT_EQ(c.hi, 0.3);
  EXPECT_FALSE(c.non_monotonic);

  const GridCritical all = grid_critical({{0.2, true}, {0.1, true}});
  EXPECT_EQ(all.kind, CriticalKind::at_or_below_grid);
  EXPECT_EQ(all.hi, 0.1);
  EXPECT_FALSE(all.lo);

  const GridCritical none = grid_critical({{0.1, true}, {0.2, false}});
  EXPECT_EQ(none.kind, CriticalKind::not_reached);
  EXPECT_FALSE(none.hi);
  EXPECT_TRUE(none.non_monotonic);

  // A pass below a failure does not count: mu* is where passing starts for good.
  const GridCritical odd = grid_critical({{0.1, true}, {0.2, false}, {0.3, true}});
  EXPECT_EQ(odd.kind, CriticalKind::bracketed);
  EXPECT_EQ(odd.hi, 0.3);
  EXPECT_TRUE(odd.non_monotonic);
  EXPECT_EQ(grid_critical({}).kind, CriticalKind::not_reached);
}

// For any threshold t in (lo, hi] and pass = (mu >= t), the bisection ends with
// lo < t <= hi, hi - lo <= precision, after exactly runs() runs fixed at the start.
TEST(SweepCritical, BisectionBracketsTheThresholdToThePrecision) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double lo = 0.02 + 0.5 * u(rng), hi = lo + 1e-3 + 0.3 * u(rng);
    const double precision = std::pow(10.0, -1.0 - 3.0 * u(rng));
    const double t = lo + (hi - lo) * (1e-9 + u(rng));
    Bisection b(lo, hi, precision);
    // The fewest runs: one fewer would leave the bracket wider than the precision.
    EXPECT_LE(std::ldexp(hi - lo, -b.runs()), precision);
    if (b.runs() > 0) {
      EXPECT_GT(std::ldexp(hi - lo, 1 - b.runs()), precision);
    }
    while (const std::optional<double> mid = b.next()) {
      ASSERT_GT(*mid, b.lo());
      ASSERT_LT(*mid, b.hi());
      b.record(*mid >= t);
    }
    EXPECT_EQ(b.steps(), b.runs());
    EXPECT_LT(b.lo(), t);
    EXPECT_GE(b.hi(), t);
    EXPECT_LE(b.hi() - b.lo(), precision * (1 + 1e-12));
  }
}

TEST(SweepCritical, BisectionTakesTheSameNumberOfRunsWhateverTheOutcomes) {
  // 0.08 / 2^4 = 0.005 exactly at the precision: 4 runs, whichever side each run takes.
  for (unsigned outcomes = 0; outcomes < 16; ++outcomes) {
    Bisection b(0.1, 0.18, 0.005);
    EXPECT_EQ(b.runs(), 4);
    for (int i = 0; b.next(); ++i) b.record((outcomes >> i) & 1u);
    EXPECT_EQ(b.steps(), 4) << outcomes;
  }
  EXPECT_EQ(Bisection(0.1, 0.103, 0.005).runs(), 0);
  EXPECT_FALSE(Bisection(0.1, 0.103, 0.005).next());
}

}  // namespace
