#pragma once
// Levant's quasi-continuous 3-sliding controller on one sliding variable, with dw~/dt as its
// input so that w~ is continuous, and a Levant differentiator for the derivatives it lacks.
//
// Levant (2005), "Quasi-continuous high-order sliding-mode controllers", IEEE TAC 50(11),
// the controller for r = 3 (s''' = h(t) + g u with |h| <= C, 0 < K_m <= g <= K_M):
//   u = -alpha [s'' + 2 (|s'| + |s|^(2/3))^(-1/2) (s' + |s|^(2/3) sgn s)]
//               / [|s''| + 2 (|s'| + |s|^(2/3))^(1/2)],
// |u| <= alpha everywhere, continuous off s = s' = s'' = 0; alpha must be large enough.
// Here s has relative degree 2 in w~ (s'' = w~ + phi), so relative degree 3 in u = dw~/dt,
// with h = dphi/dt and g = 1. Sampled at te, |s| = O(te^3), |s'| = O(te^2), |s''| = O(te).

#include <string_view>

#include "skidpad/control/differentiator.hpp"

namespace skidpad {

// Where the law's s, s', s'' come from.
enum class Qc3Derivatives {
  model,           // s, s' from the state (sliding_state); s'' by a 1st-order differentiator of s'
  differentiator,  // s, s', s'' from a 2nd-order differentiator of the samples of s
};

struct Qc3Gains {
  // Bound on |dw~/dt| [m/s^4]; see docs/controllers.md for the measurements behind it.
  double alpha = 40.0;
  Qc3Derivatives derivatives = Qc3Derivatives::model;
  // Of order n = 1 (model) or 2 (differentiator); either way L bounds |s'''| =
  // |dphi/dt + dw~/dt|, so L >= alpha + C [m/s^4].
  DifferentiatorGains diff{1, 80.0};

  // Throws std::invalid_argument("<key>.<field>: <inequality> violated: ... (values)");
  // C >= 0 is the bound on |dphi/dt| when known [m/s^4].
  void validate(std::string_view key, double C = 0.0) const;
};

// The r = 3 law above, from s [m/s], ds [m/s^2], dds [m/s^3]; 0 at the origin [m/s^4].
double qc3(double alpha, double s, double ds, double dds);

class Qc3 {
 public:
  explicit Qc3(const Qc3Gains& gains);  // validates (key "controller.qc3")

  // Restarts the differentiator at its input's first sample, s0 [m/s] or ds0 [m/s^2]
  // (derivatives 0), and the integrator at w0 [m/s^3].
  void reset(double s0, double ds0, double w0 = 0.0);

  // Takes the samples s(t_k) [m/s] and ds/dt(t_k) [m/s^2] (the differentiator source ignores
  // ds) and returns w~ [m/s^3] to hold over [t_k, t_k + te):
  // w~(t_k) = w~(t_(k-1)) + te u(t_k), u from the estimates at t_k.
  // Anti-windup (conditional integration): when the plant realised the last output less
  // `shortfall` [m/s^3] (a torque or traction limit), w~ does not move further that way.
  double step(double s, double ds, double te, double shortfall = 0.0);

  const Differentiator::Vector& estimate() const { return estimate_; }  // (s, s', s'') at t_k
  double w_tilde() const { return w_; }

 private:
  Qc3Gains gains_;
  Differentiator diff_;
  Differentiator::Vector estimate_;
  double w_ = 0.0;  // w~ [m/s^3]
};

}  // namespace skidpad
