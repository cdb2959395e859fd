#pragma once
// One run's status, the same for `run` (metrics.json and its printed line), `compare` and
// `sweep`. First match wins:
//  error          the run could not be carried out (an exception, or a sweep's worker died);
//                 only a sweep records it, `run` and `compare` stop with an exit status
//  diverged       the state became non-finite, MuJoCo reported a bad state, or the run ran
//                 away: the position error of M beyond metrics.runaway_pos or the speed of N
//                 beyond metrics.runaway_speed (simulate stops there)
//  tipped_over    the chassis' z axis left vertical by more than tipping_tilt at some sample
//                 (the MuJoCo plant's tilt_rad column)
//  lost_tracking  the position error of M never entered and stayed within metrics.tol_lost
//                 (with the heading error within metrics.tol_theta), or its RMS after
//                 metrics.settle_time is >= metrics.tol_lost
//  ok             otherwise

#include <optional>
#include <string>

#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario.hpp"
#include "skidpad/core/errors.hpp"

namespace skidpad {

enum class Status { ok, lost_tracking, tipped_over, diverged, error };

constexpr double tipping_tilt = 0.7853981633974483;  // pi/4 [rad]

std::string status_name(Status s);
Status status_from_name(const std::string& name);  // throws std::invalid_argument

struct Verdict {
  Status status = Status::ok;
  std::string reason;  // why, for every status but ok
};

// The rules applied to a run's samples as they are made (MetricsAccumulator feeds one).
class StatusTracker {
 public:
  explicit StatusTracker(const MetricsConfig& config) : config_(config) {}
  // One sample: time [s], position error of M [m], heading error [rad], chassis tilt from
  // vertical [rad] where the plant logs it.
  void add(double t, double pos_error, double theta_error, std::optional<double> tilt);
  // The status of the run that ended as `run` says; rms_pos_settled: RMS position error of M
  // after metrics.settle_time [m] (0 when the run ends before it).
  Verdict verdict(const RunOutcome& run, double rms_pos_settled) const;

 private:
  MetricsConfig config_;
  bool any_sample_ = false;
  bool last_out_ = false;                          // the last sample outside the tol_lost ball
  std::optional<std::pair<double, double>> tip_;  // first (t, tilt) beyond tipping_tilt
};

// Why the state has run away (metrics.runaway_pos, runaway_speed), or nullopt.
std::optional<std::string> runaway(const BodyState& truth, const TrackingErrors& errors,
                                   const MetricsConfig& config);

}  // namespace skidpad
