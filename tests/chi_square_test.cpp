// The chi-square cdf and quantiles against tabulated values.
#include <gtest/gtest.h>

#include "skidpad/estimation/chi_square.hpp"

namespace skidpad {
namespace {

TEST(ChiSquare, QuantilesMatchTables) {
  struct Row { double p; int k; double x; };
  const Row rows[] = {{0.95, 1, 3.841459}, {0.95, 2, 5.991465}, {0.999, 2, 13.815511},
                      {0.999, 3, 16.266236}, {0.025, 5, 0.831212}, {0.975, 5, 12.832502},
                      {0.9999, 2, 18.420681}, {0.5, 100, 99.334129}};
  for (const Row& r : rows) {
    EXPECT_NEAR(chi_square_quantile(r.p, r.k), r.x, 1e-5 * r.x) << r.p << " " << r.k;
    EXPECT_NEAR(chi_square_cdf(r.x, r.k), r.p, 1e-6) << r.p << " " << r.k;
  }
  EXPECT_EQ(chi_square_cdf(0.0, 3), 0.0);
  EXPECT_EQ(chi_square_cdf(-1.0, 3), 0.0);
}

TEST(ChiSquare, CdfIsMonotone) {
  for (int k : {1, 2, 5, 7}) {
    double last = 0.0;
    for (double x = 0.05; x < 40.0; x += 0.05) {
      const double c = chi_square_cdf(x, k);
      EXPECT_GE(c, last);
      EXPECT_LE(c, 1.0);
      last = c;
    }
  }
}

}  // namespace
}  // namespace skidpad
