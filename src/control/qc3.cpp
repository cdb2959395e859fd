#include "skidpad/control/qc3.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skidpad/control/gain_error.hpp"

namespace skidpad {

void Qc3Gains::validate(std::string_view key, double C) const {
  auto fail = [&](std::string_view field, std::string_view what) { fail_gain(key, field, what); };
  std::ostringstream os;
  if (!(std::isfinite(alpha) && alpha > C)) {
    os << "alpha > C violated: the control must dominate |dphi/dt| <= C (alpha = " << alpha
       << ", C = " << C << ")";
    fail("alpha", os.str());
  }
  if (const int n = derivatives == Qc3Derivatives::model ? 1 : 2; diff.n != n) {
    os << "n = " << n << " violated: the " << (n == 1 ? "model" : "differentiator")
       << " source differentiates to s'' (n = " << diff.n << ")";
    fail("diff.n", os.str());
  }
  if (!(diff.L >= alpha + C)) {
    os << "L >= alpha + C violated: L must bound |s'''| = |dphi/dt + dw~/dt| (L = " << diff.L
       << ", alpha = " << alpha << ", C = " << C << ")";
    fail("L", os.str());  // the scenario key controller.qc3.L
  }
  diff.validate(std::string(key) + ".diff");
}

double qc3(double alpha, double s, double ds, double dds) {
  const double s23 = std::cbrt(s * s);  // |s|^(2/3)
  const double n1 = std::abs(ds) + s23;
  if (n1 == 0.0) return dds == 0.0 ? 0.0 : -alpha * std::copysign(1.0, dds);
  const double root = std::sqrt(n1);
  const double num = dds + 2.0 * (ds + std::copysign(s23, s)) / root;
  const double den = std::abs(dds) + 2.0 * root;
  return -alpha * num / den;
}

namespace {
const Qc3Gains& validated(const Qc3Gains& gains) {
  gains.validate("controller.qc3");
  return gains;
}
}  // namespace

Qc3::Qc3(const Qc3Gains& gains) : gains_(validated(gains)), diff_(gains_.diff) { reset(0.0, 0.0); }

void Qc3::reset(double s0, double ds0, double w0) {
  const bool model = gains_.derivatives == Qc3Derivatives::model;
  diff_.reset(model ? ds0 : s0);
  estimate_ = Differentiator::Vector::Zero(3);
  estimate_(0) = s0;
  if (model) estimate_(1) = ds0;
  w_ = w0;
}

double Qc3::step(double s, double ds, double te, double shortfall) {
  if (gains_.derivatives == Qc3Derivatives::model) {
    estimate_ << s, ds, diff_.update(ds, te)(1);
  } else {
    estimate_ = diff_.update(s, te);
  }
  const double u = qc3(gains_.alpha, estimate_(0), estimate_(1), estimate_(2));
  if (!(u * shortfall > 0.0)) w_ += te * u;
  return w_;
}

}  // namespace skidpad
