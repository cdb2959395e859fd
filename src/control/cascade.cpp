#include "skidpad/control/cascade.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skidpad/control/gain_error.hpp"
#include "skidpad/control/twisting_implicit.hpp"

namespace skidpad {
namespace {

// A value with its first two time derivatives (second-order forward-mode differentiation).
struct Jet {
  double v = 0.0, d = 0.0, dd = 0.0;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
Jet operator-(Jet a) { return {-a.v, -a.d, -a.dd}; }
Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}
Jet operator*(double k, Jet a) { return {k * a.v, k * a.d, k * a.dd}; }
// f(a) from f, f', f'' at a.v.
Jet chain(Jet a, double f, double df, double ddf) {
  return {f, df * a.d, ddf * a.d * a.d + df * a.dd};
}
Jet sin(Jet a) { return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v)); }
Jet cos(Jet a) { return chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v)); }
Jet inverse(Jet a) { return chain(a, 1.0 / a.v, -1.0 / (a.v * a.v), 2.0 / (a.v * a.v * a.v)); }
Jet sqrt(Jet a) {
  const double r = std::sqrt(a.v);
  return chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}

struct Posture {
  Jet x, y, theta;  // e_x, e_y [m], e_theta [rad]
};
struct Motion {  // of N or N_r: speed along its heading, yaw rate, skid to the right
  Jet v, omega, v_x;  // [m/s], [rad/s], [m/s]
};

// The posture rates (header), each Jet carrying (rate, its derivative) in (v, d).
Posture posture_rates(const Posture& e, const Motion& robot, const Motion& ref) {
  const Jet s = sin(e.theta), c = cos(e.theta);
  return {robot.omega * e.y + ref.v * c + ref.v_x * s - robot.v,
          -robot.omega * e.x + ref.v * s - ref.v_x * c + robot.v_x,
          ref.omega - robot.omega};
}

}  // namespace

void CascadeGains::validate(std::string_view key) const {
  outer.validate(key);
  if (inner != CascadeInner::twisting && inner != CascadeInner::twisting_implicit) return;
  for (int i = 0; i < 2; ++i) {
    const TwistingGains& t = twisting[i];
    const std::string suffix = i == 0 ? "" : "[2]";
    if (!(std::isfinite(t.lambda_m) && t.lambda_m > 0.0 && std::isfinite(t.lambda_M) &&
          t.lambda_m < t.lambda_M)) {
      std::ostringstream os;
      os << "0 < lambda_m < lambda_M violated: the twisting gains of the inner law (lambda_m = "
         << t.lambda_m << ", lambda_M = " << t.lambda_M << ")";
      fail_gain(std::string(key) + suffix, t.lambda_m > 0.0 ? "lambda_M" : "lambda_m", os.str());
    }
  }
}

Eigen::Vector3d posture_of_N(const RobotParams& robot, const TrackingErrors& e) {
  // As kanayama.hpp: x~_N = x~ + d sin theta~, y~_N = y~ - d (1 - cos theta~).
  return {-(e.y - robot.d * (1.0 - std::cos(e.theta))), e.x + robot.d * std::sin(e.theta),
          -e.theta};
}

VelocityReference cascade_outer(const KanayamaGains& g, const RobotParams& robot,
                                const BodyState& body, const ReferenceSample& ref) {
  const double l = robot.l;
  const Eigen::Vector3d p = posture_of_N(robot, tracking_errors(body, ref));
  // The motions with their rates; the skid rates are not known (header).
  const Motion robot_motion{{body.v_y, body.a_y}, {body.v_theta / l, body.a_theta / l},
                            {body.v_x, 0.0}};
  const Motion ref_motion{{ref.v_yr, ref.dv_yr, ref.ddv_yr},
                          {ref.v_thetar / l, ref.dv_thetar / l, ref.ddv_thetar / l},
                          {ref.v_xr, ref.dv_xr}};
  // Rates and their derivatives: posture_rates on (posture, its rate).
  const Posture p0{{p.x()}, {p.y()}, {p.z()}};
  const Posture r0 = posture_rates(p0, robot_motion, ref_motion);
  const Posture p1{{p.x(), r0.x.v}, {p.y(), r0.y.v}, {p.z(), r0.theta.v}};
  const Posture r1 = posture_rates(p1, robot_motion, ref_motion);
  const Posture e{{p.x(), r1.x.v, r1.x.d}, {p.y(), r1.y.v, r1.y.d},
                  {p.z(), r1.theta.v, r1.theta.d}};

  const Jet inv_rho = inverse(sqrt(Jet{1.0} + e.x * e.x + e.y * e.y));  // 1 / rho [1/m]
  const Jet v = ref_motion.v * cos(e.theta) + ref_motion.v_x * sin(e.theta) +
                g.Kx * (e.x * inv_rho);
  const Jet omega = ref_motion.omega +
                    ref_motion.v * (g.Ky * (e.y * inv_rho) + g.Ktheta * sin(e.theta));
  VelocityReference out;
  out.v = {v.v, l * omega.v};
  out.dv = {v.d, l * omega.d};
  out.ddv = {v.dd, l * omega.dd};
  return out;
}

CascadeController::CascadeController(const CascadeGains& gains,
                                     const std::array<Qc3Gains, 2>& qc3,
                                     const std::array<SuperTwistingGains, 2>& super_twisting,
                                     double te, const RobotParams& robot)
    : gains_(gains), te_(te), robot_(robot) {
  gains_.validate("controller.cascade");
  if (gains_.inner == CascadeInner::qc3) qc3_.emplace(std::array{Qc3(qc3[0]), Qc3(qc3[1])});
  if (gains_.inner == CascadeInner::super_twisting)
    super_twisting_.emplace(
        std::array{SuperTwisting(super_twisting[0]), SuperTwisting(super_twisting[1])});
}

ControllerOutput CascadeController::do_step(const ControllerInput& in) {
  const VelocityReference r = cascade_outer(gains_.outer, robot_, in.body, in.ref);
  ControllerOutput out;
  out.sliding.s = Eigen::Vector2d(in.body.v_y, in.body.v_theta) - r.v;       // [m/s]
  out.sliding.ds = Eigen::Vector2d(in.body.a_y, in.body.a_theta) - r.dv;     // [m/s^2]
  const Eigen::Vector2d& s = out.sliding.s;
  const Eigen::Vector2d& ds = out.sliding.ds;
  if (qc3_ && !started_)
    for (int i = 0; i < 2; ++i) (*qc3_)[i].reset(s(i), ds(i));
  started_ = true;
  const Eigen::Vector2d shortfall = jerk_shortfall(in, last_u_);  // qc3's anti-windup
  for (int i = 0; i < 2; ++i) {
    switch (gains_.inner) {
      case CascadeInner::twisting:
        out.w_tilde(i) = twisting(gains_.twisting[i], s(i), ds(i));  // (9), (10)
        break;
      case CascadeInner::twisting_implicit:
        out.w_tilde(i) = twisting_implicit(gains_.twisting[i], s(i), ds(i), te_);
        break;
      case CascadeInner::qc3:
        out.w_tilde(i) = (*qc3_)[i].step(s(i), ds(i), te_, shortfall(i));
        break;
      case CascadeInner::super_twisting:
        out.w_tilde(i) = (*super_twisting_)[i].step(s(i), ds(i), te_);
        break;
    }
  }
  out.command.level = CommandLevel::jerk;
  out.command.u = out.w_tilde + r.ddv;  // s'' = u - d2v*/dt2
  last_u_ = out.command.u;
  return out;
}

}  // namespace skidpad
