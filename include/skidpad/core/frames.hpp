#pragma once
// Frames and angles. World frame W: x, y on the ground, z up. Body axes (model.md):
// longitudinal e_l(theta) = (-sin theta, cos theta), so theta = 0 drives along +y;
// lateral e_t(theta) = (cos theta, sin theta), to the right of the heading.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace skidpad {

inline Eigen::Vector2d e_l(double theta) { return {-std::sin(theta), std::cos(theta)}; }
inline Eigen::Vector2d e_t(double theta) { return {std::cos(theta), std::sin(theta)}; }

// Wraps an angle to (-pi, pi] [rad].
inline double wrap_angle(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  if (std::abs(a) < std::numbers::pi) return a;  // remainder's value here, without its cost
  double w = std::remainder(a, two_pi);  // in [-pi, pi]
  if (w <= -std::numbers::pi) w += two_pi;
  return w;
}

// Heading of a body whose forward axis e_l is forward_W (world frame), unwrapped to lie
// within pi of theta_near [rad].
inline double heading(const Eigen::Vector3d& forward_W, double theta_near) {
  return theta_near + wrap_angle(std::atan2(-forward_W.x(), forward_W.y()) - theta_near);
}

}  // namespace skidpad
