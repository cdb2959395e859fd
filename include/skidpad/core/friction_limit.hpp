#pragma once
// mu_phys: the least wheel-ground friction for which a reference can be driven at all by a
// robot with two driven wheels on one axle and a frictionless support (caster) ahead or
// behind, from the nominal rigid-body model and its static normal loads.
//
// Frame: body axes at N along the reference's heading, f forward (e_l), g to the left (-e_t).
// At each reference sample the centre of mass G (b ahead of N) accelerates by
//   a_Nf = dv_yr/dt + omega v_xr,   a_Ng = -dv_xr/dt + omega v_yr    (omega = v_thetar / l)
//   a_Gf = a_Nf - omega^2 b,        a_Gg = a_Ng + alpha b            (alpha = dv_thetar/dt / l)
// and the ground must supply F = m (a_G - g_plane) (g_plane: gravity along the ground) and the
// yaw moment I_G alpha. The caster takes no horizontal force, so with the wheels at
// (-b, +-h) from G:
//   F_fL + F_fR = F_f,  F_gL + F_gR = F_g,  h (F_fR - F_fL) - b F_g = I_G alpha,
// which leaves only the split of F_g between the wheels free. Normal loads from the
// moment balance about G (height z above the ground, caster c ahead of N, g_n normal gravity):
//   N_L + N_R = m (g_n (c - b) + z F_f / m) / c,   N_R - N_L = z F_g / h,
// (lateral load transfer to the outer wheel, longitudinal to the axle when accelerating
// with the caster ahead). mu at a sample is the least over the split of
// max(|F_L| / N_L, |F_R| / N_R); mu_phys the largest over the reference (infinite if a wheel
// would lift).

#include <Eigen/Core>

#include "skidpad/core/reference.hpp"

namespace skidpad {

struct SupportModel {
  double mass = 30.0;     // m [kg]
  double b = 0.2;         // centre of mass ahead of N [m]
  double height = 0.35;   // z: centre of mass above the ground [m]
  double caster = 0.65;   // c: caster contact ahead of N [m] (negative: behind)
  double h = 0.5;         // half-track [m]
  double I_G = 5.0;       // yaw inertia about the vertical through G [kg m^2]
  Eigen::Vector2d g_plane = Eigen::Vector2d::Zero();  // gravity along the ground, world [m/s^2]
  double g_normal = 9.81;  // gravity normal to the ground [m/s^2]
};

// The least friction at one reference sample [-]; l the scale of v_theta [m].
double sample_friction(const SupportModel& s, const ReferenceSample& ref, double l);

// max of sample_friction over the reference's samples [-].
double physical_friction(const SupportModel& s, const ReferenceTrajectory& reference, double l);

}  // namespace skidpad
