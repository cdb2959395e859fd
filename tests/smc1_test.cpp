// First-order sliding mode with a boundary layer on s'' = p(t) + w~: sigma reaches the layer
// and stays, w~ does not chatter inside it, and the sampling condition te k / phi < 2 that
// validate checks is where chattering starts.

#include "skidpad/control/smc1.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sliding_plants.hpp"

namespace skidpad {
namespace {

struct Outcome {
  double left_layer = 0.0;  // last time |sigma| > phi [s]
  double sigma_max = 0.0;   // max |sigma| on [10, 30) s [m/s^2]
  double tv_rate = 0.0;     // total variation of w~ per second on [10, 30) s [m/s^4]
  double p_rate = 0.0;      // the same for -p(t_k), what exact rejection would show [m/s^4]
  double drive_max = 0.0;   // max |p + c ds| on [10, 30) s, what drives sigma [m/s^3]
};

// From s = 1, ds = 0 (sigma = 1, outside the layer) against p = 0.5 sin 1.3t + 0.3 sin(2.9t + 1).
Outcome run(const Smc1Gains& g, double te) {
  const test::SinePerturbation p;
  const auto tr = test::run_double_integrator(
      [&](double, double s, double ds, double) { return smc1(g, s, ds); }, p, 1.0, 0.0, te, 30.0);
  std::vector<double> sigma, minus_p;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    sigma.push_back(tr.ds[k] + g.c * tr.s[k]);
    minus_p.push_back(-p.value(tr.t[k]));
  }
  const std::size_t begin = tr.index(10.0), end = tr.t.size();
  Outcome out;
  for (std::size_t k = 0; k < end; ++k) {
    if (std::abs(sigma[k]) > g.phi) out.left_layer = tr.t[k];
  }
  out.sigma_max = test::max_abs(sigma, begin, end);
  for (std::size_t k = begin; k < end; ++k)
    out.drive_max = std::max(out.drive_max, std::abs(p.value(tr.t[k]) + g.c * tr.ds[k]));
  out.tv_rate = test::total_variation(tr.w, begin, end) / 20.0;
  out.p_rate = test::total_variation(minus_p, begin, end) / 20.0;
  return out;
}

TEST(Smc1, ReachesTheLayerAndDoesNotChatterInside) {
  // Inside the layer w~ = -k sigma / phi, so d sigma/dt = -(k / phi) sigma + (p + c ds): a
  // first-order filter of gain phi / k, whence |sigma| <= phi / k max |p + c ds| once the
  // entry transient has decayed (time constant phi / k = 20 ms). Under the zero-order hold
  // the discrete filter sigma+ = (1 - te k / phi) sigma + te (p + c ds) has the same bound
  // for 0 < te k / phi <= 1. Defaults c = 1, k = 5, phi = 0.1, te k / phi = 0.5, 0.25, 0.1.
  // Measured max |sigma| / bound: 0.99960, 0.99936, 0.99925 (the inputs are slow against the
  // 50 rad/s filter, so the bound is nearly attained); in the layer from 0.17 s; TV(w~) 0.654
  // per second against TV(-p) 0.644.
  const Smc1Gains g;
  for (double te : {0.01, 0.005, 0.002}) {
    const Outcome out = run(g, te);
    std::cout << "te " << te << ": left the layer last at " << out.left_layer
              << " s; max |sigma| " << out.sigma_max << " against phi / k max |p + c ds| = "
              << g.phi / g.k * out.drive_max << "; TV/s w~ " << out.tv_rate << ", -p "
              << out.p_rate << "\n";
    EXPECT_LT(out.left_layer, 0.5);
    EXPECT_LE(out.sigma_max, g.phi / g.k * out.drive_max);
    EXPECT_LT(out.tv_rate, 1.05 * out.p_rate);
  }
}

TEST(Smc1, ChatteringStartsWhereValidateSaysItDoes) {
  // Measured TV(w~) per second: 0.653 at te k / phi = 1.9 (te = 0.038), 221 at 2.1
  // (te = 0.042), against TV(-p) = 0.64.
  const Smc1Gains g;
  const Outcome stable = run(g, 0.038), chattering = run(g, 0.042);
  std::cout << "TV/s w~ at te k / phi = 1.9: " << stable.tv_rate
            << ", at 2.1: " << chattering.tv_rate << "\n";
  EXPECT_NO_THROW(g.validate("controller.smc1", 0.038));
  EXPECT_THROW(g.validate("controller.smc1", 0.042), std::invalid_argument);
  EXPECT_LT(stable.tv_rate, 1.05 * stable.p_rate);
  EXPECT_GT(chattering.tv_rate, 100.0 * chattering.p_rate);
}

void expect_invalid(const Smc1Gains& g, double te, double K, const std::string& start) {
  try {
    g.validate("controller.smc1", te, K);
    FAIL() << "no throw, expected " << start;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(start, 0), 0u) << e.what();
  }
}

TEST(Smc1, ValidateNamesTheViolatedCondition) {
  EXPECT_NO_THROW(Smc1Gains{}.validate("controller.smc1", 0.01, 0.8));
  Smc1Gains g;
  g.c = -1.0;
  expect_invalid(g, 0.01, 0.0, "controller.smc1.c: c > 0 violated");
  expect_invalid(Smc1Gains{}, 0.01, 6.0, "controller.smc1.k: k > K violated");
  g = {};
  g.phi = 0.0;
  expect_invalid(g, 0.01, 0.0, "controller.smc1.phi: phi > 0 violated");
  expect_invalid(Smc1Gains{}, 0.05, 0.0, "controller.smc1.phi: te k / phi < 2 violated");
}

}  // namespace
}  // namespace skidpad
