#pragma once
// The critical friction mu* of one group (a controller and the other varied values): the
// lowest friction from which on every run passes (ok: ran to the end and tracked within
// the tolerance). Found on the grid, then refined by bisection between the highest failing
// and the lowest passing grid friction.

#include <optional>
#include <utility>
#include <vector>

namespace skidpad {

enum class CriticalKind {
  bracketed,         // lo fails, hi passes and so does every grid friction above
  at_or_below_grid,  // every grid friction passes: mu* <= the lowest, hi
  not_reached,       // the highest grid friction fails: no mu* on this grid
};

struct GridCritical {
  CriticalKind kind = CriticalKind::not_reached;
  std::optional<double> lo;    // the grid friction just below hi; it fails [-]
  std::optional<double> hi;    // the lowest grid friction from which every grid point passes [-]
  bool non_monotonic = false;  // some grid friction below lo (or, not reached, any) passes
};

// mu_pass: (friction [-], passes) for each grid point of the group, in any order.
GridCritical grid_critical(std::vector<std::pair<double, bool>> mu_pass);

// Bisection of [lo, hi], lo failing and hi passing; mu* = hi. It takes the fewest runs n
// with (hi - lo) / 2^n <= precision, a number fixed at the start whatever the outcomes.
class Bisection {
 public:
  Bisection(double lo, double hi, double precision);

  // The friction to run next (the middle of the bracket), or nullopt after the last run.
  std::optional<double> next() const;
  void record(bool passes);             // the outcome of the run at next()
  int steps() const { return steps_; }  // runs recorded
  int runs() const { return runs_; }    // runs the bisection takes
  double lo() const { return lo_; }     // [-]
  double hi() const { return hi_; }     // [-]

 private:
  double lo_, hi_;
  int runs_ = 0, steps_ = 0;
};

}  // namespace skidpad
