#include "skidpad/study/sweep_critical.hpp"

#include <algorithm>

namespace skidpad {

GridCritical grid_critical(std::vector<std::pair<double, bool>> mu_pass) {
  std::sort(mu_pass.begin(), mu_pass.end());
  GridCritical c;
  // first: the index from which every point passes (size() when the top fails).
  std::size_t first = mu_pass.size();
  while (first > 0 && mu_pass[first - 1].second) --first;
  const auto passes = [](const std::pair<double, bool>& p) { return p.second; };
  if (first == mu_pass.size()) {
    c.kind = CriticalKind::not_reached;
    c.non_monotonic = std::any_of(mu_pass.begin(), mu_pass.end(), passes);
    return c;
  }
  c.hi = mu_pass[first].first;
  if (first == 0) {
    c.kind = CriticalKind::at_or_below_grid;
    return c;
  }
  c.kind = CriticalKind::bracketed;
  c.lo = mu_pass[first - 1].first;
  c.non_monotonic = std::any_of(mu_pass.begin(), mu_pass.begin() + (first - 1), passes);
  return c;
}

Bisection::Bisection(double lo, double hi, double precision) : lo_(lo), hi_(hi) {
  for (double width = hi - lo; width > precision; width /= 2) ++runs_;  // halving is exact
}

std::optional<double> Bisection::next() const {
  if (steps_ >= runs_) return std::nullopt;
  return lo_ + 0.5 * (hi_ - lo_);
}

void Bisection::record(bool passes) {
  const double mid = *next();
  (passes ? hi_ : lo_) = mid;
  ++steps_;
}

}  // namespace skidpad
