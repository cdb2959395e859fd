#include "skidpad/core/reference.hpp"

#include <algorithm>
#include <cmath>

#include "skidpad/core/checks.hpp"
#include "skidpad/core/frames.hpp"

namespace skidpad {

double skid_step(const RobotParams& robot, double v_x, double v_y, double v_theta, double h) {
  constexpr double v_min = 1e-6;  // below this speed the skid is taken as fully damped [m/s]
  const double v = std::max(std::sqrt(v_x * v_x + v_y * v_y + v_theta * v_theta), v_min);
  const double a = 2.0 * robot.Gx / (robot.eps * robot.m * v);  // (6) [1/s]
  const double b = v_y * v_theta / robot.l;                       // (6) [m/s^2]
  const double v_ss = b / a;
  return v_ss + (v_x - v_ss) * std::exp(-a * h);
}

namespace {

struct Pose {
  Eigen::Vector2d p_WN;  // N_r, world [m]
  double theta;          // [rad]
};

ReferenceSample make_sample(const ReferenceSpec& spec, const RobotParams& robot, double t,
                            const Pose& pose, double v_xr) {
  const ProfileValue vy = evaluate(spec.v_yr, t), vt = evaluate(spec.v_thetar, t);
  ReferenceSample s;
  s.t = t;
  s.theta_r = pose.theta;
  s.p_WMr = pose.p_WN + robot.d * e_l(pose.theta);
  s.v_xr = v_xr;
  s.v_yr = vy.v;
  s.v_thetar = vt.v;
  const double v = std::sqrt(v_xr * v_xr + vy.v * vy.v + vt.v * vt.v);
  s.dv_xr = -2.0 * robot.Gx / (robot.eps * robot.m * std::max(v, 1e-6)) * v_xr +
            vy.v * vt.v / robot.l;  // (6)
  s.dv_yr = vy.dv;
  s.dv_thetar = vt.dv;
  s.ddv_yr = vy.ddv;
  s.ddv_thetar = vt.ddv;
  return s;
}

// |a| of M_r: with A = v_xr - d/l v_thetar, B = v_yr, v_M = A e_t + B e_l, de_t = e_l dtheta,
// de_l = -e_t dtheta, so a_M = (A' - B theta') e_t + (B' + A theta') e_l.
double acceleration_of_M(const RobotParams& robot, const ReferenceSample& s) {
  const double A = s.v_xr - robot.d / robot.l * s.v_thetar;
  const double dA = s.dv_xr - robot.d / robot.l * s.dv_thetar;
  const double w = s.v_thetar / robot.l;
  return std::hypot(dA - s.v_yr * w, s.dv_yr + A * w);
}

// The grid's last index, after checking the inputs.
std::size_t last_index(const ReferenceSpec& spec, const RobotParams& robot, double duration,
                       double dt) {
  robot.validate();
  require_positive("reference: dt", dt);
  require_non_negative("reference: duration", duration);
  if (duration / dt > max_reference_samples)
    throw std::invalid_argument("reference: duration / dt = " + number_text(duration / dt) +
                                " samples, at most " + number_text(max_reference_samples));
  validate(spec.v_yr, "reference.v_yr");
  validate(spec.v_thetar, "reference.v_thetar");
  return static_cast<std::size_t>(std::llround(duration / dt));
}

}  // namespace

ReferenceStream::ReferenceStream(const ReferenceSpec& spec, const RobotParams& robot,
                                 double duration, double dt)
    : spec_(spec),
      robot_(robot),
      dt_(dt),
      n_(last_index(spec, robot, duration, dt)),
      p_WN_(spec.p_WMr0 - robot.d * e_l(spec.theta_r0)),
      theta_(spec.theta_r0),
      v_xr_(spec.v_xr0) {}

ReferenceSample ReferenceStream::next() {
  const ReferenceSpec& spec = spec_;
  const RobotParams& robot = robot_;
  const double dt = dt_;
  const double t = static_cast<double>(k_) * dt;
  Pose pose{p_WN_, theta_};
  const ReferenceSample sample = make_sample(spec, robot, t, pose, v_xr_);
  max_acceleration_ = std::max(max_acceleration_, acceleration_of_M(robot, sample));
  if (k_++ == n_) return sample;
  const double v_xr = v_xr_;
  // v_xr over the step: exact (6) with coefficients frozen at the midpoint; linear in between.
  const ProfileValue ym = evaluate(spec.v_yr, t + 0.5 * dt);
  const ProfileValue tm = evaluate(spec.v_thetar, t + 0.5 * dt);
  const double v_xr_next = skid_step(robot, v_xr, ym.v, tm.v, dt);
  // Pose by RK4: dp_N/dt = v_xr e_t + v_yr e_l, dtheta/dt = v_thetar / l.
  auto rate = [&](double tau, const Pose& q) {
    const double v_x = v_xr + (v_xr_next - v_xr) * (tau - t) / dt;
    const double v_y = evaluate(spec.v_yr, tau).v;
    const double v_th = evaluate(spec.v_thetar, tau).v;
    return Pose{v_x * e_t(q.theta) + v_y * e_l(q.theta), v_th / robot.l};
  };
  auto add = [](const Pose& q, const Pose& k, double h) {
    return Pose{q.p_WN + h * k.p_WN, q.theta + h * k.theta};
  };
  const Pose k1 = rate(t, pose);
  const Pose k2 = rate(t + 0.5 * dt, add(pose, k1, 0.5 * dt));
  const Pose k3 = rate(t + 0.5 * dt, add(pose, k2, 0.5 * dt));
  const Pose k4 = rate(t + dt, add(pose, k3, dt));
  p_WN_ += dt / 6.0 * (k1.p_WN + 2.0 * k2.p_WN + 2.0 * k3.p_WN + k4.p_WN);
  theta_ += dt / 6.0 * (k1.theta + 2.0 * k2.theta + 2.0 * k3.theta + k4.theta);
  v_xr_ = v_xr_next;
  return sample;
}

ReferenceTrajectory::ReferenceTrajectory(const ReferenceSpec& spec, const RobotParams& robot,
                                         double duration, double dt)
    : dt_(dt) {
  ReferenceStream stream(spec, robot, duration, dt);
  samples_.reserve(stream.size());
  while (!stream.done()) samples_.push_back(stream.next());
  max_acceleration_ = stream.max_acceleration();
}

ReferenceSample ReferenceTrajectory::at(double t) const {
  const double u = std::clamp(t / dt_, 0.0, static_cast<double>(samples_.size() - 1));
  const auto k = static_cast<std::size_t>(std::floor(u));
  const double f = u - static_cast<double>(k);
  if (k + 1 >= samples_.size() || f < 1e-9) return samples_[k];
  if (f > 1.0 - 1e-9) return samples_[k + 1];
  const ReferenceSample& a = samples_[k];
  const ReferenceSample& b = samples_[k + 1];
  auto mix = [f](double x, double y) { return x + f * (y - x); };
  ReferenceSample s;
  s.t = t;
  s.p_WMr = a.p_WMr + f * (b.p_WMr - a.p_WMr);
  s.theta_r = mix(a.theta_r, b.theta_r);
  s.v_xr = mix(a.v_xr, b.v_xr);
  s.v_yr = mix(a.v_yr, b.v_yr);
  s.v_thetar = mix(a.v_thetar, b.v_thetar);
  s.dv_xr = mix(a.dv_xr, b.dv_xr);
  s.dv_yr = mix(a.dv_yr, b.dv_yr);
  s.dv_thetar = mix(a.dv_thetar, b.dv_thetar);
  s.ddv_yr = mix(a.ddv_yr, b.ddv_yr);
  s.ddv_thetar = mix(a.ddv_thetar, b.ddv_thetar);
  return s;
}

}  // namespace skidpad
