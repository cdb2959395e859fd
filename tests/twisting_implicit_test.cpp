// Implicit twisting: the returned control solves its inclusion; on the perturbed double
// integrator it converges with O(te^2) accuracy and without the numerical chattering of the
// explicit sampled law.

#include "skidpad/control/twisting_implicit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sliding_plants.hpp"

namespace skidpad {
namespace {

// True when w in -k1 Sgn(s+) - k2 Sgn(ds+) up to tol, the signs at the backward-Euler
// prediction ds+ = ds + h w, s+ = s + h ds+.
bool solves_inclusion(const TwistingGains& g, double s, double ds, double h, double w, double tol) {
  const double k1 = 0.5 * (g.lambda_M + g.lambda_m), k2 = 0.5 * (g.lambda_M - g.lambda_m);
  const double ds_next = ds + h * w, s_next = s + h * ds_next;
  // Range of -k Sgn(x): a point, or [-k, k] when x is zero within the rounding of its terms.
  auto range = [](double k, double x, double scale) {
    if (std::abs(x) <= 1e-12 * scale) return std::pair{-k, k};
    const double v = x > 0.0 ? -k : k;
    return std::pair{v, v};
  };
  const auto r1 = range(k1, s_next, std::abs(s) + std::abs(h * ds) + std::abs(h * h * w));
  const auto r2 = range(k2, ds_next, std::abs(ds) + std::abs(h * w));
  return w >= r1.first + r2.first - tol && w <= r1.second + r2.second + tol;
}

TEST(TwistingImplicit, ReturnsTheSolutionOfTheInclusion) {
  const TwistingGains g{1.0, 16.0};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> state(-1.0, 1.0);
  const double hs[] = {0.001, 0.01, 0.05, 0.5};
  for (int i = 0; i < 20000; ++i) {
    const double h = hs[i % 4];
    // States from far away down to the boundary layer |s| ~ h^2, |ds| ~ h.
    const double scale = std::pow(10.0, -4.0 * std::abs(state(rng)));
    const double s = scale * state(rng), ds = scale * state(rng) / std::sqrt(h);
    const double w = twisting_implicit(g, s, ds, h);
    ASSERT_TRUE(solves_inclusion(g, s, ds, h, w, 1e-9 * g.lambda_M))
        << "s = " << s << ", ds = " << ds << ", h = " << h << ", w = " << w;
  }
  // At the origin the control is zero; far away it is the explicit law.
  EXPECT_EQ(twisting_implicit(g, 0.0, 0.0, 0.01), 0.0);
  EXPECT_EQ(twisting_implicit(g, 1.0, 1.0, 0.01), -16.0);
  EXPECT_EQ(twisting_implicit(g, 1.0, -1.0, 0.01), -1.0);
}

// Steady state of s'' = phi(t) + w from s = 1, ds = 0: statistics over [10, 20) s.
struct Outcome {
  double s_max = 0.0;     // max |s| [m/s]
  double tv_rate = 0.0;   // total variation of w per second [m/s^4]
  double phi_rate = 0.0;  // the same for -phi(t_k), what exact rejection would show [m/s^4]
};

const TwistingGains kGains{1.0, 16.0};  // the paper's lambda_m1, lambda_M1

Outcome outcome(bool implicit, double te) {
  const test::SinePerturbation phi;  // |phi| <= 0.8 < lambda_m, lambda_M > lambda_m + 1.6
  const auto tr = test::run_double_integrator(
      [&](double, double s, double ds, double h) {
        return implicit ? twisting_implicit(kGains, s, ds, h) : twisting(kGains, s, ds);
      },
      phi, 1.0, 0.0, te, 20.0);
  const std::size_t begin = tr.index(10.0), end = tr.t.size();
  std::vector<double> minus_phi;
  for (double t : tr.t) minus_phi.push_back(-phi.value(t));
  return {test::max_abs(tr.s, begin, end), test::total_variation(tr.w, begin, end) / 10.0,
          test::total_variation(minus_phi, begin, end) / 10.0};
}

TEST(TwistingImplicit, ConvergesWithSecondOrderAccuracy) {
  // Measured max |s| on [10, 20] s: 1.99e-3 at te = 0.05, 4.96e-4 at te = 0.025: ratio 4.01.
  const Outcome coarse = outcome(true, 0.05), fine = outcome(true, 0.025);
  std::cout << "max |s|: " << coarse.s_max << " at te = 0.05, " << fine.s_max
            << " at te = 0.025, ratio " << coarse.s_max / fine.s_max << "\n";
  EXPECT_LT(coarse.s_max, 4e-3);
  EXPECT_GT(coarse.s_max / fine.s_max, 3.0);
  EXPECT_LT(coarse.s_max / fine.s_max, 5.0);
}

TEST(TwistingImplicit, NoNumericalChatteringAtLargeSamplingPeriods) {
  // Measured control variation per second on [10, 20] s [m/s^4]:
  //   te = 0.05: explicit 248, implicit 0.693; te = 0.01: explicit 1288, implicit 0.685;
  //   -phi itself: 0.685. The implicit control varies only as much as the perturbation it
  //   rejects, and its |s| is 24 times smaller than the explicit law's at te = 0.05.
  for (double te : {0.05, 0.01}) {
    const Outcome imp = outcome(true, te), expl = outcome(false, te);
    std::cout << "te = " << te << ": TV/s explicit " << expl.tv_rate << ", implicit " << imp.tv_rate
              << ", -phi " << imp.phi_rate << "; max |s| explicit " << expl.s_max << ", implicit "
              << imp.s_max << "\n";
    EXPECT_LT(imp.tv_rate, expl.tv_rate / 100.0);
    EXPECT_LT(imp.tv_rate, 1.05 * imp.phi_rate);
    EXPECT_LT(imp.s_max, expl.s_max);
  }
}

TEST(TwistingImplicit, RejectsANonPositiveStepAndBadGainsInReleaseBuildsToo) {
  const TwistingGains g{1.0, 16.0};
  EXPECT_THROW(twisting_implicit(g, 0.1, 0.0, 0.0), std::invalid_argument);  // h = 0
  EXPECT_THROW(twisting_implicit(g, 0.1, 0.0, -0.01), std::invalid_argument);
  EXPECT_THROW(twisting_implicit(TwistingGains{2.0, 1.0}, 0.1, 0.0, 0.01), std::invalid_argument);
  EXPECT_NO_THROW(twisting_implicit(g, 0.1, 0.0, 0.01));
}

}  // namespace
}  // namespace skidpad
