#include "skidpad/estimation/planar_ekf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>  // inverse()
#include <algorithm>
#include <array>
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

// Where G = F - I, F = d ekf_transition / dx, is nonzero: F is the identity plus these 15
// entries (row, col), in the order of LinearisedStep::G's values. A compile-time pattern: the
// loops over it below unroll to straight-line code.
struct Entry {
  int row, col;
};
constexpr std::array<Entry, 15> g_pattern{{{PX, TH}, {PY, TH}, {PX, VX}, {PY, VX}, {PX, VY},
                                           {PY, VY}, {PX, BG}, {PY, BG}, {TH, BG}, {VX, VX},
                                           {VX, VY}, {VX, BG}, {VY, VX}, {VY, BG}, {VY, BA}}};

// The transition and its Jacobian, computed together (they share the skid step).
struct LinearisedStep {
  EkfState next;
  std::array<double, g_pattern.size()> G;  // G's entries at g_pattern
};

LinearisedStep linearised_step(const EkfModel& model, const EkfState& x, const ImuInput& u,
                               double dt) {
  const double omega = u.gyro_z - x[BG];  // [rad/s]
  const double th = theta_mid(x, omega, dt);
  const Eigen::Vector2d et = e_t(th), el = e_l(th);  // d e_t / d th = e_l, d e_l / d th = -e_t
  const double c = x[VX] - model.d * omega;
  SkidStep skid{x[VX], 1.0, 0.0, 0.0};  // random walk
  if (model.skid == SkidModel::skid) skid = skid_step(model, x[VX], x[VY], omega, dt);
  LinearisedStep s;
  s.next = x;
  s.next.segment<2>(PX) += dt * (c * et + x[VY] * el);
  s.next[TH] = x[TH] + omega * dt;
  s.next[VX] = skid.value;
  s.next[VY] = x[VY] + dt * (u.accel_y - x[BA] - omega * x[VX]);
  const Eigen::Vector2d d_th = dt * (c * el - x[VY] * et);           // dp+/d theta_m
  const Eigen::Vector2d d_bg = dt * model.d * et - 0.5 * dt * d_th;  // omega = gyro - b_g
  s.G = {d_th.x(),        d_th.y(),      dt * et.x(),         dt * et.y(), dt * el.x(),
         dt * el.y(),      d_bg.x(),      d_bg.y(),            -dt,         skid.d_vx - 1.0,
         skid.d_vy,        -skid.d_omega, -dt * omega,         dt * x[VX],  -dt};
  return s;
}

}  // namespace

EkfState ekf_transition(const EkfModel& model, const EkfState& x, const ImuInput& u, double dt) {
  return linearised_step(model, x, u, dt).next;
}

EkfCov ekf_transition_jacobian(const EkfModel& model, const EkfState& x, const ImuInput& u,
                               double dt) {
  EkfCov F = EkfCov::Identity();
  const LinearisedStep s = linearised_step(model, x, u, dt);
  for (std::size_t e = 0; e < g_pattern.size(); ++e)
    F(g_pattern[e].row, g_pattern[e].col) += s.G[e];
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
      slide_model_([&] {
        EkfModel m = model;
        m.skid = SkidModel::random_walk;
        return m;
      }()),
      q_(q),
      gate_chi2_{chi_square_quantile(gate, 1), chi_square_quantile(gate, 2),
                 chi_square_quantile(gate, 3)},
      x_(x0),
      P_(P0) {}

void PlanarEkf::predict(const ImuInput& u, double dt) {
  const LinearisedStep s = linearised_step(sliding() ? slide_model_ : model_, x_, u, dt);
  x_ = s.next;
  // P+ = F P F' with F = I + G: FP = P + G P, then P+ = FP + FP G', each column by column
  // (240 multiply-adds; two dense 8 x 8 products take 1024).
  EkfCov FP;
  for (int j = 0; j < ekf_dim; ++j) {
    FP.col(j) = P_.col(j);
    for (std::size_t e = 0; e < g_pattern.size(); ++e)
      FP(g_pattern[e].row, j) += s.G[e] * P_(g_pattern[e].col, j);
  }
  P_ = FP;
#pragma GCC unroll 15
  for (std::size_t e = 0; e < g_pattern.size(); ++e)
    P_.col(g_pattern[e].row) += s.G[e] * FP.col(g_pattern[e].col);
  const double q[ekf_dim] = {q_.pose, q_.pose, q_.theta, sliding() ? slide_noise_ : q_.v_x,
                             q_.v_y,   q_.b_g,  q_.b_a,   q_.k_e};
  for (int i = 0; i < ekf_dim; ++i) P_(i, i) += q[i] * q[i] * dt;
}

template <int M, std::size_t N>
bool PlanarEkf::update(const Eigen::Matrix<double, M, 1>& nu, const SparseRows<N>& H,
                       const Eigen::Matrix<double, M, M>& R) {
  using MatMM = Eigen::Matrix<double, M, M>;
  using Mat8M = Eigen::Matrix<double, ekf_dim, M>;
  // X H' for an 8 x 8 X from H's nonzero columns (each row of H has two or fewer, so these
  // are the sums of the dense product, 16 multiply-adds instead of 64 per row).
  const auto times_Ht = [&H](const EkfCov& X) {
    Mat8M XHt = Mat8M::Zero();
    for (const SparseEntry& h : H) XHt.col(h.row) += h.value * X.col(h.col);
    return XHt;
  };
  const Mat8M PHt = times_Ht(P_);
  MatMM HPHt = MatMM::Zero();
  for (const SparseEntry& h : H) HPHt.row(h.row) += h.value * PHt.row(h.col);
  const MatMM S = HPHt + R;
  const Eigen::LLT<MatMM> llt(S);
  if (llt.info() != Eigen::Success) return false;
  const double d2 = nu.dot(llt.solve(nu));  // squared Mahalanobis distance
  if (!(d2 <= gate_chi2_[M - 1])) return false;
  // S is M x M (M <= 3) and positive definite: its closed-form inverse is cheaper than a
  // triangular solve with 8 right-hand sides.
  const Mat8M K = PHt * MatMM(S.inverse());
  x_ += K * nu;
  // Joseph form (I - K H) P (I - K H)' + K R K' (in exact arithmetic symmetric and PSD for
  // any K; as computed, symmetric to rounding), grouped through the 8 x M factors:
  // A = (I - K H) P = P - K (P H')' as P is symmetric, then
  // A (I - K H)' + K R K' = A - (A H' - K R) K'. A H' - K R is P H' - K S, zero for the exact
  // gain, but only computed from A does P stay positive definite (lab's 1 mm fixes).
  const EkfCov A = P_ - K * PHt.transpose();
  P_ = A - (times_Ht(A) - K * R) * K.transpose();
  return true;
}

bool PlanarEkf::update_encoders(const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
                                const ImuInput& u) {
  const double scale = 1.0 + x_[KE], omega = u.gyro_z - x_[BG];
  const SparseRows<4> H{{{0, VY, scale}, {0, KE, x_[VY]}, {1, BG, -scale}, {1, KE, omega}}};
  const Eigen::Vector2d nu(z[0] - scale * x_[VY], z[1] - scale * omega);
  return update<2>(nu, H, R);
}

bool PlanarEkf::update_fix(const Eigen::Vector2d& p, double sigma, double heading,
                           double heading_sigma) {
  const Eigen::Vector2d nu_p = p - fix_position(model_, x_);
  const Eigen::Vector2d h_th = fix_position_jacobian(model_, x_).col(TH);  // the rest is [I 0]
  const SparseRows<4> Hp{{{0, PX, 1.0}, {0, TH, h_th.x()}, {1, PY, 1.0}, {1, TH, h_th.y()}}};
  if (!(heading_sigma > 0.0))
    return update<2>(nu_p, Hp, Eigen::Matrix2d::Identity() * sigma * sigma);
  Eigen::Vector3d nu(nu_p.x(), nu_p.y(), wrap_angle(heading - x_[TH]));
  const SparseRows<5> H{{Hp[0], Hp[1], Hp[2], Hp[3], {2, TH, 1.0}}};
  const Eigen::Vector3d r(sigma * sigma, sigma * sigma, heading_sigma * heading_sigma);
  return update<3>(nu, H, Eigen::Matrix3d(r.asDiagonal()));
}

void PlanarEkf::reset_to_fix(const Eigen::Vector2d& p, double sigma, double heading,
                             double heading_sigma, double theta_sigma, double v_sigma) {
  // Heading: the fix's (a new error, uncorrelated), or the filter's with independent noise
  // added up to theta_sigma; velocities the same up to v_sigma.
  auto at_least = [this](int i, double sd) { P_(i, i) = std::max(P_(i, i), sd * sd); };
  if (heading_sigma > 0.0) {
    x_[TH] += wrap_angle(heading - x_[TH]);
    P_.row(TH).setZero();
    P_.col(TH).setZero();
    P_(TH, TH) = heading_sigma * heading_sigma;
  } else {
    at_least(TH, theta_sigma);
  }
  at_least(VX, v_sigma);
  at_least(VY, v_sigma);
  // p_M = p - a(theta) with the arm a: its error is the fix's (independent) less J = da/dtheta
  // times the heading's.
  const Eigen::Vector2d J = fix_position_jacobian(model_, x_).col(TH);
  x_.segment<2>(PX) += p - fix_position(model_, x_);
  const Eigen::Matrix<double, 2, ekf_dim> C = -J * P_.row(TH);
  P_.middleRows<2>(PX) = C;
  P_.middleCols<2>(PX) = C.transpose();
  P_.block<2, 2>(PX, PX) =
      sigma * sigma * Eigen::Matrix2d::Identity() + P_(TH, TH) * J * J.transpose();
}

}  // namespace skidpad
