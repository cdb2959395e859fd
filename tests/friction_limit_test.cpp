// mu_phys: closed forms on the straight line, the brute-force optimum of the lateral split at
// random samples, the lower bound of the total force over the total wheel load, lift-off.

#include "skidpad/core/friction_limit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

const SupportModel kSupport;  // 30 kg, b 0.2 m, z 0.35 m, caster 0.65 m, h 0.5 m

TEST(FrictionLimit, ConstantSpeedOnTheFlatNeedsNone) {
  ReferenceSample r;
  r.v_yr = 1.5;
  EXPECT_DOUBLE_EQ(sample_friction(kSupport, r, 1.0), 0.0);
}

TEST(FrictionLimit, StraightAccelerationShiftsLoadToTheAxle) {
  const SupportModel& s = kSupport;
  for (double a : {0.5, 2.0, -1.0}) {
    ReferenceSample r;
    r.v_yr = 1.0;
    r.dv_yr = a;
    const double W = s.mass * (s.g_normal * (s.caster - s.b) + s.height * a) / s.caster;
    EXPECT_NEAR(sample_friction(s, r, 1.0), s.mass * std::abs(a) / W, 1e-12) << a;
  }
}

// The optimum over the split by brute force on a fine grid, with the loads recomputed here.
double brute_force(const SupportModel& s, const ReferenceSample& ref, double l) {
  const double omega = ref.v_thetar / l, alpha = ref.dv_thetar / l;
  const double a_f = ref.dv_yr + omega * ref.v_xr - omega * omega * s.b;
  const double a_g = -ref.dv_xr + omega * ref.v_yr + alpha * s.b;
  const double F_f = s.mass * (a_f - s.g_plane.dot(e_l(ref.theta_r)));
  const double F_g = s.mass * (a_g + s.g_plane.dot(e_t(ref.theta_r)));
  // Moments about G: yaw (wheels at (-b, +-h)), roll and pitch with the caster at c - b.
  const double D = (s.I_G * alpha + s.b * F_g) / s.h;
  const double W = (s.mass * s.g_normal * (s.caster - s.b) + s.height * F_f) / s.caster;
  const double NL = (W - s.height * F_g / s.h) / 2, NR = (W + s.height * F_g / s.h) / 2;
  double best = INFINITY;
  for (int i = -20000; i <= 20000; ++i) {
    const double x = i * 1e-4 * (std::abs(F_g) + 1.0);
    best = std::min(best, std::max(std::hypot((F_f - D) / 2, x) / NL,
                                   std::hypot((F_f + D) / 2, F_g - x) / NR));
  }
  return best;
}

TEST(FrictionLimit, SplitIsOptimalAndBeatsNoTotalForceBound) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SupportModel s = kSupport;
  for (int i = 0; i < 40; ++i) {
    s.g_plane = i % 4 == 0 ? Eigen::Vector2d(1.2 * u(rng), 1.2 * u(rng)) : Eigen::Vector2d::Zero();
    ReferenceSample r;
    r.theta_r = 3 * u(rng);
    r.v_yr = 1 + u(rng);
    r.v_thetar = u(rng);
    r.dv_yr = u(rng);
    r.dv_thetar = u(rng);
    r.v_xr = 0.02 * u(rng);
    const double mu = sample_friction(s, r, 1.0);
    ASSERT_TRUE(std::isfinite(mu));
    EXPECT_NEAR(mu, brute_force(s, r, 1.0), 1e-4 * (1 + mu)) << i;
    EXPECT_LE(mu, brute_force(s, r, 1.0) + 1e-9) << i;
    // max of the wheels' ratios >= total horizontal force over total wheel load.
    const double omega = r.v_thetar;
    const Eigen::Vector2d a(r.dv_yr + omega * r.v_xr - omega * omega * s.b,
                            -r.dv_xr + omega * r.v_yr + r.dv_thetar * s.b);
    const Eigen::Vector2d g(s.g_plane.dot(e_l(r.theta_r)), -s.g_plane.dot(e_t(r.theta_r)));
    const double W = (s.mass * s.g_normal * (s.caster - s.b) + s.height * s.mass * (a - g).x()) /
                     s.caster;
    EXPECT_GE(mu, s.mass * (a - g).norm() / W - 1e-12) << i;
  }
}

TEST(FrictionLimit, AWheelThatWouldLiftNeedsInfiniteFriction) {
  ReferenceSample r;  // 3 m/s on a 0.5 m radius: 18 m/s^2 sideways, the inner wheel lifts
  r.v_yr = 3.0;
  r.v_thetar = 6.0;
  EXPECT_TRUE(std::isinf(sample_friction(kSupport, r, 1.0)));
}

}  // namespace
}  // namespace skidpad
