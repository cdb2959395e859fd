#pragma once
// The chi-square distribution: gates of the EKF (Mahalanobis distance) and the NEES bands.

namespace skidpad {

// P(X <= x) for X ~ chi-square with k >= 1 degrees of freedom; 0 for x <= 0.
double chi_square_cdf(double x, int k);

// The p-quantile (0 < p < 1) of chi-square with k degrees of freedom, by bisection on the cdf.
double chi_square_quantile(double p, int k);

}  // namespace skidpad
