// The cascade tracker: the outer law's velocity references and their model derivatives
// against finite differences along exact unicycle motions, its Lyapunov function along the
// kinematic unicycle from far starts, the bounds on its commands, and the closed loop on the
// paper plant from a grid of starts with each inner law.

#include "skidpad/control/cascade.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "skidpad/core/frames.hpp"
#include "skidpad/plant/paper_plant.hpp"

namespace skidpad {
namespace {

const RobotParams kRobot;  // l = 1 m, d = 0.2 m

// A smooth skid-free unicycle motion of N: speed v(t) [m/s] and yaw rate omega(t) [rad/s] as
// sinusoids, the pose integrated with RK4 at 1e-5 s from (p0, theta0).
struct Motion {
  double v0, av, fv, w0, aw, fw;
  Eigen::Vector2d p0 = Eigen::Vector2d::Zero();
  double theta0 = 0.0;

  double v(double t) const { return v0 + av * std::sin(fv * t); }
  double dv(double t) const { return av * fv * std::cos(fv * t); }
  double ddv(double t) const { return -av * fv * fv * std::sin(fv * t); }
  double w(double t) const { return w0 + aw * std::sin(fw * t); }
  double dw(double t) const { return aw * fw * std::cos(fw * t); }
  double ddw(double t) const { return -aw * fw * fw * std::sin(fw * t); }

  // Pose of N at t.
  std::pair<Eigen::Vector2d, double> pose(double t) const {
    Eigen::Vector3d x(p0.x(), p0.y(), theta0);
    auto f = [&](double tau, const Eigen::Vector3d& s) {
      const Eigen::Vector2d d = v(tau) * e_l(s.z());
      return Eigen::Vector3d(d.x(), d.y(), w(tau));
    };
    const int n = static_cast<int>(std::lround(t / 1e-5));
    const double h = n ? t / n : 0.0;
    for (int k = 0; k < n; ++k) {
      const double tau = k * h;
      const Eigen::Vector3d k1 = f(tau, x), k2 = f(tau + h / 2, x + h / 2 * k1),
                            k3 = f(tau + h / 2, x + h / 2 * k2), k4 = f(tau + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return {x.head<2>(), x.z()};
  }
};

BodyState body_at(const Motion& m, double t) {
  const auto [p, theta] = m.pose(t);
  BodyState b;
  b.p_WM = p + kRobot.d * e_l(theta);
  b.theta = theta;
  b.v_y = m.v(t);
  b.v_theta = kRobot.l * m.w(t);
  b.a_y = m.dv(t);
  b.a_theta = kRobot.l * m.dw(t);
  return b;
}

ReferenceSample reference_at(const Motion& m, double t) {
  const auto [p, theta] = m.pose(t);
  ReferenceSample r;
  r.t = t;
  r.p_WMr = p + kRobot.d * e_l(theta);
  r.theta_r = theta;
  r.v_yr = m.v(t), r.dv_yr = m.dv(t), r.ddv_yr = m.ddv(t);
  r.v_thetar = kRobot.l * m.w(t), r.dv_thetar = kRobot.l * m.dw(t);
  r.ddv_thetar = kRobot.l * m.ddw(t);
  return r;
}

TEST(Cascade, ZeroErrorGivesTheReferenceVelocities) {
  const KanayamaGains g{1.0, 1.0, 2.0};
  const Motion m{1.0, 0.3, 0.7, 0.2, 0.1, 1.1};
  for (double t : {0.0, 0.5, 2.0}) {
    const VelocityReference r = cascade_outer(g, kRobot, body_at(m, t), reference_at(m, t));
    EXPECT_NEAR(r.v.x(), m.v(t), 1e-9);
    EXPECT_NEAR(r.v.y(), kRobot.l * m.w(t), 1e-9);
    EXPECT_NEAR(r.dv.x(), m.dv(t), 1e-9);
    EXPECT_NEAR(r.dv.y(), kRobot.l * m.dw(t), 1e-9);
    EXPECT_NEAR(r.ddv.x(), m.ddv(t), 1e-8);
    EXPECT_NEAR(r.ddv.y(), kRobot.l * m.ddw(t), 1e-8);
  }
}

TEST(Cascade, ModelDerivativesMatchFiniteDifferences) {
  // Random robot and reference motions with large errors (up to 3 m, any heading): the rates
  // and second derivatives of (v*, v_theta*) equal central differences of the law.
  const KanayamaGains g{1.3, 0.8, 1.7};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_d = 0.0, worst_dd = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Motion robot{1.0 + 0.5 * u(rng), 0.4 * u(rng), 1.0 + u(rng), 0.5 * u(rng),
                       0.3 * u(rng),       1.2 + u(rng), {3 * u(rng), 3 * u(rng)}, 3 * u(rng)};
    const Motion ref{1.0 + 0.3 * u(rng), 0.3 * u(rng), 0.8, 0.3 * u(rng), 0.2 * u(rng), 1.5};
    const double t = 1.0, h = 1e-3;
    auto at = [&](double tau) {
      return cascade_outer(g, kRobot, body_at(robot, tau), reference_at(ref, tau));
    };
    const VelocityReference mid = at(t), lo = at(t - h), hi = at(t + h);
    worst_d = std::max(worst_d, ((hi.v - lo.v) / (2 * h) - mid.dv).cwiseAbs().maxCoeff());
    worst_dd = std::max(worst_dd, ((hi.dv - lo.dv) / (2 * h) - mid.ddv).cwiseAbs().maxCoeff());
  }
  std::printf("worst derivative residual %.3g m/s^2, second %.3g m/s^3\n", worst_d, worst_dd);
  EXPECT_LT(worst_d, 1e-5);
  EXPECT_LT(worst_dd, 1e-5);
}

// Kinematic unicycle N following (v*, omega*) exactly from a far start; returns the final
// posture norm and checks V = ln(1 + e_x^2 + e_y^2) / 2 + (1 - cos e_theta) / Ky never rises.
double follow_outer(const KanayamaGains& g, const Eigen::Vector3d& start, double v_r,
                    double omega_r, double duration) {
  const double h = 1e-3;
  Eigen::Vector2d p_WN(start.x(), start.y());
  double theta = start.z();
  double V_prev = INFINITY;
  double norm = 0.0;
  Eigen::Vector2d p_ref = Eigen::Vector2d::Zero();
  double theta_ref = 0.0;
  for (int k = 0; k * h < duration; ++k) {
    BodyState b;
    b.p_WM = p_WN + kRobot.d * e_l(theta);
    b.theta = theta;
    ReferenceSample r;
    r.p_WMr = p_ref + kRobot.d * e_l(theta_ref);
    r.theta_r = theta_ref;
    r.v_yr = v_r;
    r.v_thetar = kRobot.l * omega_r;
    const VelocityReference c = cascade_outer(g, kRobot, b, r);
    const Eigen::Vector3d e = posture_of_N(kRobot, tracking_errors(b, r));
    const double V = std::sqrt(1 + e.x() * e.x() + e.y() * e.y()) - 1 + (1 - std::cos(e.z())) / g.Ky;
    EXPECT_LE(V, V_prev + 1e-9) << "V rises at t = " << k * h;
    V_prev = V;
    norm = e.norm();
    // Bounded commands (header).
    EXPECT_LE(std::abs(c.v.x() - v_r * std::cos(e.z())), g.Kx + 1e-12);
    EXPECT_LE(std::abs(c.v.y() / kRobot.l - omega_r), v_r * (g.Ky + g.Ktheta) + 1e-12);
    // Exact arcs for robot and reference over h.
    auto arc = [h](Eigen::Vector2d& p, double& th, double v, double w) {
      const double half = 0.5 * w * h;
      const double sinc = std::abs(half) < 1e-9 ? 1.0 : std::sin(half) / half;
      p += v * h * sinc * e_l(th + half);
      th += w * h;
    };
    arc(p_WN, theta, c.v.x(), c.v.y() / kRobot.l);
    arc(p_ref, theta_ref, v_r, omega_r);
  }
  return norm;
}

TEST(Cascade, OuterLawConvergesFromFarStartsWithBoundedCommands) {
  const KanayamaGains g{1.0, 1.0, 2.0};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), angle(-2.8, 2.8);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d start(pos(rng), pos(rng), angle(rng));
    const double omega_r = i % 2 ? 0.1 : -0.1;
    EXPECT_LT(follow_outer(g, start, 1.0, omega_r, 60.0), 1e-3)
        << "start " << start.transpose() << ", omega_r " << omega_r;
  }
}

// A closed loop on the paper plant (singular-perturbation skid, jerk input) on the paper's
// circle (v_yr = 1 m/s, v_thetar = v_thetar) from M at (x, y), heading theta, v_y = 1 m/s;
// returns (RMS position error, max |theta~|) over [20, 30] s.
std::pair<double, double> paper_run(Controller& c, double x, double y, double theta,
                                    double v_thetar) {
  ReferenceSpec spec;
  spec.v_thetar = ConstantProfile{v_thetar};
  const double te = 0.01;
  const ReferenceTrajectory reference(spec, kRobot, 30.0, te);
  BodyState initial;
  initial.p_WM = {x, y};
  initial.theta = theta;
  initial.v_y = 1.0;
  PaperPlant plant(kRobot, initial, 1e-4);
  double sum = 0.0, worst_theta = 0.0;
  int n = 0;
  const auto& samples = reference.samples();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ControllerOutput out = c.step({samples[k].t, plant.measure(), samples[k]});
    const TrackingErrors e = tracking_errors(plant.truth(), samples[k]);
    if (samples[k].t >= 20.0) {
      sum += e.x * e.x + e.y * e.y, ++n;
      worst_theta = std::max(worst_theta, std::abs(e.theta));
    }
    if (k + 1 < samples.size()) plant.advance(out.command, te);
  }
  return {std::sqrt(sum / n), worst_theta};
}

TEST(Cascade, ConvergesOnThePaperPlantFromAGridOfStartsWithEveryInnerLaw) {
  // theta0 in {-pi/2, 0, pi/2}, lateral offset {-2, 2} m, longitudinal {-2, 2} m, both circle
  // directions: 24 starts per inner law, all within 1 cm and 0.01 rad after 20 s.
  for (CascadeInner inner : {CascadeInner::twisting, CascadeInner::twisting_implicit,
                             CascadeInner::qc3, CascadeInner::super_twisting}) {
    CascadeGains gains;
    gains.inner = inner;
    int ok = 0, total = 0;
    double worst = 0.0;
    for (double theta : {-std::numbers::pi / 2, 0.0, std::numbers::pi / 2})
      for (double x : {-2.0, 2.0})
        for (double y : {-2.0, 2.0})
          for (double v_thetar : {0.1, -0.1}) {
            CascadeController c(gains, {}, {}, 0.01, kRobot);
            const auto [rms, th] = paper_run(c, x, y, theta, v_thetar);
            ok += rms < 0.01 && th < 0.01;
            ++total;
            worst = std::max(worst, rms);
          }
    std::printf("inner %s: %d / %d converge, worst RMS after 20 s %.3g m\n",
                cascade_inner_names[static_cast<int>(inner)], ok, total, worst);
    EXPECT_EQ(ok, total) << cascade_inner_names[static_cast<int>(inner)];
  }
}

TEST(Cascade, ValidateNamesTheKey) {
  CascadeGains g;
  EXPECT_NO_THROW(g.validate("controller.cascade"));
  g.outer.Ky = -1.0;
  try {
    g.validate("controller.cascade");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("controller.cascade.Ky: ", 0), 0u) << e.what();
  }
  g = {};
  g.twisting[1] = {5.0, 3.0};
  try {
    g.validate("controller.cascade");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("controller.cascade[2].lambda_M: ", 0), 0u) << e.what();
  }
  g.inner = CascadeInner::qc3;  // the twisting gains are not used then
  EXPECT_NO_THROW(g.validate("controller.cascade"));
}

}  // namespace
}  // namespace skidpad
