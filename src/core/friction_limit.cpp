#include "skidpad/core/friction_limit.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "skidpad/core/frames.hpp"

namespace skidpad {

double sample_friction(const SupportModel& s, const ReferenceSample& ref, double l) {
  const double omega = ref.v_thetar / l, alpha = ref.dv_thetar / l;  // [rad/s], [rad/s^2]
  const double a_f = ref.dv_yr + omega * ref.v_xr - omega * omega * s.b;  // [m/s^2]
  const double a_g = -ref.dv_xr + omega * ref.v_yr + alpha * s.b;        // [m/s^2]
  const double g_f = s.g_plane.dot(e_l(ref.theta_r)), g_g = -s.g_plane.dot(e_t(ref.theta_r));
  const double F_f = s.mass * (a_f - g_f), F_g = s.mass * (a_g - g_g);  // [N]
  const double D = (s.I_G * alpha + s.b * F_g) / s.h;                    // F_fR - F_fL [N]
  const double F_fL = 0.5 * (F_f - D), F_fR = 0.5 * (F_f + D);
  const double W = (s.mass * s.g_normal * (s.caster - s.b) + s.height * F_f) / s.caster;
  const double N_L = 0.5 * (W - s.height * F_g / s.h), N_R = 0.5 * (W + s.height * F_g / s.h);
  if (!(N_L > 0.0 && N_R > 0.0)) return std::numeric_limits<double>::infinity();
  // The search below depends on these five alone: a steady path repeats them sample after
  // sample, so the last result is kept (bitwise-equal inputs give the same bits).
  thread_local double last_in[5] = {}, last_mu = -1.0;
  const double in[5] = {F_fL, F_fR, F_g, N_L, N_R};
  if (last_mu >= 0.0 && std::memcmp(in, last_in, sizeof in) == 0) return last_mu;
  // max of two convex functions of the left wheel's lateral force x: golden-section search on
  // [min(0, F_g), max(0, F_g)], where the optimum lies (outside it both forces grow).
  auto mu = [&](double x) {
    return std::max(std::hypot(F_fL, x) / N_L, std::hypot(F_fR, F_g - x) / N_R);
  };
  double lo = std::min(0.0, F_g), hi = std::max(0.0, F_g);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100 && hi - lo > 1e-12 * (1.0 + std::abs(F_g)); ++i) {
    const double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    if (mu(x1) <= mu(x2))
      hi = x2;
    else
      lo = x1;
  }
  std::memcpy(last_in, in, sizeof in);
  return last_mu = mu(0.5 * (lo + hi));
}

double physical_friction(const SupportModel& s, const ReferenceTrajectory& reference, double l) {
  double worst = 0.0;
  for (const ReferenceSample& ref : reference.samples())
    worst = std::max(worst, sample_friction(s, ref, l));
  return worst;
}

}  // namespace skidpad
