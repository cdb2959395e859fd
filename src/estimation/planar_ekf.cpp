#include "skidpad/estimation/planar_ekf.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "skidpad/core/frames.hpp"
#include "skidpad/estimation/chi_square.hpp"

namespace skidpad {
namespace {

enum : int { PX, PY, TH, VX, VY, BG, BA, KE };
constexpr double v_min = 1e-6;  // below this speed the skid is taken as fully damped [m/s]

// The skid step of (6), v_x+ = beta + (v_x - beta) E with a = c / v, beta = v_y omega / a,
// E = exp(-a dt), and its partial derivatives by (v_x, v_y, omega).
struct SkidStep {
  double value = 0.0;
  double d_vx = 0.0, d_vy = 0.0, d_omega = 0.0;
};

SkidStep skid_step(const EkfModel& m, double v_x, double v_y, double omega, double dt) {
  const double c = 2.0 * m.Gx / (m.eps * m.m);  // a v [m/s^2]
  const double v_raw = std::sqrt(v_x * v_x + v_y * v_y + m.l * m.l * omega * omega);
  const bool floored = v_raw < v_min;
  const double v = floored ? v_min : v_raw;
  const double a = c / v, E = std::exp(-a * dt);
  const double beta = v_y * omega * v / c;
  SkidStep s;
  s.value = beta + (v_x - beta) * E;
  // dv/dq (zero where floored), then d beta/dq and dE/dq.
  const double dv[3] = {floored ? 0.0 : v_x / v, floored ? 0.0 : v_y / v,
                        floored ? 0.0 : m.l * m.l * omega / v};
  const double dprod[3] = {0.0, omega, v_y};  // d(v_y omega)/dq
  double out[3];
  for (int i = 0; i < 3; ++i) {
    const double dbeta = v / c * dprod[i] + v_y * omega / c * dv[i];
    const double dE = E * dt * c / (v * v) * dv[i];
    out[i] = (1.0 - E) * dbeta + (v_x - beta) * dE + (i == 0 ? E : 0.0);
  }
  s.d_vx = out[0], s.d_vy = out[1], s.d_omega = out[2];
  return s;
}

double theta_mid(const EkfState& x, double omega, double dt) { return x[TH] + 0.5 * omega * dt; }

}  // namespace

EkfState ekf_transition(const EkfModel& model, const EkfState& x, const ImuInput& u, double dt) {
  const double omega = u.gyro_z - x[BG];  // [rad/s]
  const double th = theta_mid(x, omega, dt);
  EkfState n = x;
  n.segment<2>(PX) += dt * ((x[VX] - model.d * omega) * e_t(th) + x[VY] * e_l(th));
  n[TH] = x[TH] + omega * dt;
  if (model.skid == SkidModel::skid) n[VX] = skid_step(model, x[VX], x[VY], omega, dt).value;
  n[VY] = x[VY] + dt * (u.accel_y - x[BA] - omega * x[VX]);
  return n;
}

EkfCov ekf_transition_jacobian(const EkfModel& model, const EkfState& x, const ImuInput& u,
                               double dt) {
  const double omega = u.gyro_z - x[BG];
  const double th = theta_mid(x, omega, dt);
  const Eigen::Vector2d et = e_t(th), el = e_l(th);  // d e_t / d th = e_l, d e_l / d th = -e_t
  const double c = x[VX] - model.d * omega;
  const Eigen::Vector2d d_th = dt * (c * el - x[VY] * et);  // dp+/d theta_m
  EkfCov F = EkfCov::Identity();
  F.block<2, 1>(PX, TH) = d_th;
  F.block<2, 1>(PX, VX) = dt * et;
  F.block<2, 1>(PX, VY) = dt * el;
  F.block<2, 1>(PX, BG) = dt * model.d * et - 0.5 * dt * d_th;  // omega = gyro - b_g
  F(TH, BG) = -dt;
  if (model.skid == SkidModel::skid) {
    const SkidStep s = skid_step(model, x[VX], x[VY], omega, dt);
    F(VX, VX) = s.d_vx;
    F(VX, VY) = s.d_vy;
    F(VX, BG) = -s.d_omega;
  }
  F(VY, VX) = -dt * omega;
  F(VY, BG) = dt * x[VX];
  F(VY, BA) = -dt;
  return F;
}

Eigen::Vector2d fix_position(const EkfModel& model, const EkfState& x) {
  return x.segment<2>(PX) + model.fix_arm.x() * e_t(x[TH]) + model.fix_arm.y() * e_l(x[TH]);
}

Eigen::Matrix<double, 2, ekf_dim> fix_position_jacobian(const EkfModel& model, const EkfState& x) {
  Eigen::Matrix<double, 2, ekf_dim> H = Eigen::Matrix<double, 2, ekf_dim>::Zero();
  H.block<2, 2>(0, PX).setIdentity();
  H.col(TH) = model.fix_arm.x() * e_l(x[TH]) - model.fix_arm.y() * e_t(x[TH]);
  return H;
}

PlanarEkf::PlanarEkf(const EkfModel& model, const EkfProcessNoise& q, double gate,
                     const EkfState& x0, const EkfCov& P0)
    : model_(model),
      q_(q),
      gate_chi2_{chi_square_quantile(gate, 1), chi_square_quantile(gate, 2),
                 chi_square_quantile(gate, 3)},
      x_(x0),
      P_(P0) {}

void PlanarEkf::predict(const ImuInput& u, double dt) {
  const EkfCov F = ekf_transition_jacobian(model_, x_, u, dt);
  x_ = ekf_transition(model_, x_, u, dt);
  P_ = F * P_ * F.transpose();
  const double q[ekf_dim] = {q_.pose, q_.pose, q_.theta, q_.v_x, q_.v_y, q_.b_g, q_.b_a, q_.k_e};
  for (int i = 0; i < ekf_dim; ++i) P_(i, i) += q[i] * q[i] * dt;
}

template <int M>
bool PlanarEkf::update(const Eigen::Matrix<double, M, 1>& nu,
                       const Eigen::Matrix<double, M, ekf_dim>& H,
                       const Eigen::Matrix<double, M, M>& R) {
  const Eigen::Matrix<double, ekf_dim, M> PHt = P_ * H.transpose();
  const Eigen::Matrix<double, M, M> S = H * PHt + R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return false;
  const double d2 = nu.dot(llt.solve(nu));  // squared Mahalanobis distance
  if (!(d2 <= gate_chi2_[M - 1])) return false;
  const Eigen::Matrix<double, ekf_dim, M> K = llt.solve(PHt.transpose()).transpose();
  x_ += K * nu;
  const EkfCov IKH = EkfCov::Identity() - K * H;  // Joseph form: stays symmetric, PSD
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  return true;
}

bool PlanarEkf::update_encoders(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                const ImuInput& u) {
  const double scale = 1.0 + x_[KE], omega = u.gyro_z - x_[BG];
  Eigen::Matrix<double, 2, ekf_dim> H = Eigen::Matrix<double, 2, ekf_dim>::Zero();
  H(0, VY) = scale;
  H(0, KE) = x_[VY];
  H(1, BG) = -scale;
  H(1, KE) = omega;
  const Eigen::Vector2d nu(z[0] - scale * x_[VY], z[1] - scale * omega);
  return update<2>(nu, H, R);
}

bool PlanarEkf::update_fix(const Eigen::Vector2d& p, double sigma, double heading,
                           double heading_sigma) {
  const Eigen::Vector2d nu_p = p - fix_position(model_, x_);
  const Eigen::Matrix<double, 2, ekf_dim> Hp = fix_position_jacobian(model_, x_);
  if (!(heading_sigma > 0.0))
    return update<2>(nu_p, Hp, Eigen::Matrix2d::Identity() * sigma * sigma);
  Eigen::Vector3d nu(nu_p.x(), nu_p.y(), wrap_angle(heading - x_[TH]));
  Eigen::Matrix<double, 3, ekf_dim> H = Eigen::Matrix<double, 3, ekf_dim>::Zero();
  H.topRows<2>() = Hp;
  H(2, TH) = 1.0;
  const Eigen::Vector3d r(sigma * sigma, sigma * sigma, heading_sigma * heading_sigma);
  return update<3>(nu, H, Eigen::Matrix3d(r.asDiagonal()));
}

}  // namespace skidpad
