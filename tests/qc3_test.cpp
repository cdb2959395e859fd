// The quasi-continuous 3-sliding controller: the law's bounds, and on the perturbed triple
// integrator s''' = dphi/dt + dw~/dt (s'' = phi + w~, w~ held over te) finite-time
// convergence with the O(te^3) accuracy of a third-order sliding mode.

#include "skidpad/control/qc3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>

#include "sliding_plants.hpp"

namespace skidpad {
namespace {

TEST(Qc3, LawIsBoundedByAlphaAndOpposesTheState) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double scale = std::pow(10.0, -6.0 * std::abs(x(rng)));
    const double s = scale * x(rng), ds = scale * x(rng), dds = scale * x(rng);
    ASSERT_LE(std::abs(qc3(2.5, s, ds, dds)), 2.5 * (1.0 + 1e-15)) << s << " " << ds << " " << dds;
  }
  EXPECT_EQ(qc3(2.5, 0.0, 0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(qc3(2.5, 0.0, 0.0, 1.0), -2.5);
  EXPECT_LT(qc3(2.5, 1e-3, 0.0, 0.0), 0.0);
  EXPECT_GT(qc3(2.5, 0.0, -1e-3, 0.0), 0.0);
  // Homogeneity of degree 0 with weights (3, 2, 1) on (s, s', s''): u(k^3 s, k^2 s', k s'') = u.
  for (double k : {1e-3, 0.1, 10.0}) {
    EXPECT_NEAR(qc3(2.5, k * k * k * 0.3, k * k * -0.7, k * 0.2), qc3(2.5, 0.3, -0.7, 0.2), 1e-12);
  }
}

// The differentiator source, n = 2: all of s, s', s'' from the samples of s (default
// alpha = 20, L = 30).
Qc3Gains differentiator_gains(double alpha = 20.0, double L = 30.0) {
  Qc3Gains g;
  g.alpha = alpha;
  g.derivatives = Qc3Derivatives::differentiator;
  g.diff = {2, L};
  return g;
}

// A closed-loop run from s = 1, s' = 0, w~ = 0 against phi = 0.5 sin 1.3t + 0.3 sin(2.9t + 1),
// |dphi/dt| <= 1.52.
test::Trace run(double te, const Qc3Gains& gains = differentiator_gains()) {
  Qc3 law(gains);
  law.reset(1.0, 0.0, 0.0);
  return test::run_double_integrator(
      [&](double, double s, double ds, double h) { return law.step(s, ds, h); },
      test::SinePerturbation{}, 1.0, 0.0, te, 40.0);
}

struct Steady {
  double s_max = 0.0;    // max |s| on [10, 40) s [m/s]
  double s_rms = 0.0;    // RMS of s on [10, 40) s [m/s]
  double reached = 0.0;  // last time |s| > 2 s_max [s]
};

Steady steady(const test::Trace& tr) {
  const std::size_t begin = tr.index(10.0), end = tr.t.size();
  Steady st;
  st.s_max = test::max_abs(tr.s, begin, end);
  double sum = 0.0;
  for (std::size_t k = begin; k < end; ++k) sum += tr.s[k] * tr.s[k];
  st.s_rms = std::sqrt(sum / static_cast<double>(end - begin));
  for (std::size_t k = 0; k < end; ++k) {
    if (std::abs(tr.s[k]) > 2.0 * st.s_max) st.reached = tr.t[k];
  }
  return st;
}

TEST(Qc3, TripleIntegratorConvergesInFiniteTimeWithThirdOrderAccuracy) {
  // Third order: halving te divides the steady |s| by 8 in theory; second order would be 4.
  // Over eight gain pairs (alpha, L) measured ratios te -> te/2 (0.01 -> 0.005 -> 0.0025):
  // the RMS of s from 6.98 to 8.91, the max |s| (a noisier statistic of a sampled 3-sliding
  // mode) from 4.91 to 9.52; the band reached by 7.8 s at the latest (alpha 5). Tested: RMS
  // ratio in [6, 10] and max ratio above 4 (better than second order) for every pair; the
  // printed table is the measurement.
  const std::pair<double, double> gains[] = {{20, 30}, {5, 10},  {10, 15}, {10, 30},
                                             {15, 20}, {15, 40}, {20, 25}, {20, 40}};
  for (const auto& [alpha, L] : gains) {
    const Qc3Gains g = differentiator_gains(alpha, L);
    const Steady a = steady(run(0.01, g)), b = steady(run(0.005, g)), c = steady(run(0.0025, g));
    std::cout << "alpha " << alpha << ", L " << L << ": max |s| " << a.s_max << ", " << b.s_max
              << ", " << c.s_max << "; ratios max " << a.s_max / b.s_max << ", "
              << b.s_max / c.s_max << "; RMS " << a.s_rms / b.s_rms << ", " << b.s_rms / c.s_rms
              << "; reached at " << a.reached << ", " << b.reached << ", " << c.reached << " s\n";
    SCOPED_TRACE("alpha " + std::to_string(alpha) + ", L " + std::to_string(L));
    for (const auto& [coarse, fine] : {std::pair{a, b}, std::pair{b, c}}) {
      EXPECT_GT(coarse.s_max / fine.s_max, 4.0);
      EXPECT_GE(coarse.s_rms / fine.s_rms, 6.0);
      EXPECT_LE(coarse.s_rms / fine.s_rms, 10.0);
    }
    // Finite time: the band, 8 times narrower at each halving, is reached by about the same
    // time.
    for (const Steady& st : {a, b, c}) EXPECT_LT(st.reached, 10.0);
  }
}

TEST(Qc3, ControlIsLipschitzWithConstantAlpha) {
  // |w~_k - w~_(k-1)| <= alpha te: w~ has no jumps, unlike twisting's +/-lambda switches.
  // Measured steady variation of w~: 14.7 m/s^4 per second at te = 0.01 (explicit twisting
  // with lambda = 1, 16 on the double integrator: 1288).
  const double te = 0.01, alpha = differentiator_gains().alpha;
  const auto tr = run(te);
  for (std::size_t k = 1; k < tr.w.size(); ++k) {
    ASSERT_LE(std::abs(tr.w[k] - tr.w[k - 1]), alpha * te * (1.0 + 1e-12)) << "k = " << k;
  }
  const double tv_rate = test::total_variation(tr.w, tr.index(10.0), tr.w.size()) / 30.0;
  std::cout << "TV(w~) per second on [10, 40) s: " << tv_rate << "\n";
  EXPECT_LE(tv_rate, alpha);
}

void expect_invalid(const Qc3Gains& g, double C, const std::string& start) {
  try {
    g.validate("controller.qc3", C);
    FAIL() << "no throw, expected " << start;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(start, 0), 0u) << e.what();
  }
}

TEST(Qc3, AntiWindupStopsTheIntegratorOnlyInTheDirectionTheActuatorCannotGo) {
  // Far from the origin the law pushes w~ down (u = -alpha); a shortfall of the same sign as
  // u (the plant realised less of it) holds w~, one of the other sign or none lets it move.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  const Qc3Gains g;  // alpha 40
  for (int i = 0; i < 1000; ++i) {
    const double s = x(rng), ds = x(rng), w0 = 10.0 * x(rng), shortfall = 5.0 * x(rng);
    Qc3 free(g), limited(g);
    free.reset(s, ds, w0);
    limited.reset(s, ds, w0);
    const double w_free = free.step(s, ds, 0.01), w_limited = limited.step(s, ds, 0.01, shortfall);
    const double du = w_free - w0;  // te u
    if (du * shortfall > 0.0)
      EXPECT_EQ(w_limited, w0) << s << " " << ds << " " << shortfall;
    else
      EXPECT_EQ(w_limited, w_free) << s << " " << ds << " " << shortfall;
  }
}

TEST(Qc3, ValidateNamesTheViolatedCondition) {
  EXPECT_NO_THROW(Qc3Gains{}.validate("controller.qc3", 1.5));
  EXPECT_NO_THROW(Qc3Gains{}.validate("controller.qc3", 10.0));
  Qc3Gains g;
  g.alpha = -1.0;
  expect_invalid(g, 0.0, "controller.qc3.alpha: alpha > C violated");
  expect_invalid(Qc3Gains{}, Qc3Gains{}.alpha, "controller.qc3.alpha: alpha > C violated");
  g = {};
  g.diff.n = 2;
  expect_invalid(g, 0.0, "controller.qc3.diff.n: n = 1 violated");
  g = differentiator_gains();
  g.diff.n = 1;
  expect_invalid(g, 0.0, "controller.qc3.diff.n: n = 2 violated");
  EXPECT_NO_THROW(differentiator_gains().validate("controller.qc3", 10.0));
  g = {};
  g.diff.L = g.alpha;
  expect_invalid(g, 1.0, "controller.qc3.L: L >= alpha + C violated");
  g = {};
  g.diff.lambda[0] = 0.5;
  expect_invalid(g, 0.0, "controller.qc3.diff.lambda: lambda_0 > 1 violated");
  EXPECT_THROW(Qc3{g}, std::invalid_argument);
}

}  // namespace
}  // namespace skidpad
