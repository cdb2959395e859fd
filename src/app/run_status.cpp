#include "skidpad/app/run_status.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skidpad/app/number_text.hpp"

namespace skidpad {
namespace {

const char* const names[] = {"ok", "lost_tracking", "tipped_over", "diverged", "error"};

std::string message(const char* what, double value, const char* unit) {
  return std::string(what) + " " + number_text(value) + unit;
}

}  // namespace

std::string status_name(Status s) { return names[static_cast<int>(s)]; }

Status status_from_name(const std::string& name) {
  for (int i = 0; i < 5; ++i)
    if (name == names[i]) return static_cast<Status>(i);
  throw std::invalid_argument("unknown status '" + name + "'");
}

void StatusTracker::add(double t, double pos_error, double theta_error,
                        std::optional<double> tilt) {
  any_sample_ = true;
  last_out_ = pos_error > config_.tol_lost || std::abs(theta_error) > config_.tol_theta;
  if (tilt && *tilt > tipping_tilt && !tip_) tip_ = {t, *tilt};
}

Verdict StatusTracker::verdict(const RunOutcome& run, double rms_pos_settled) const {
  if (run.status == RunStatus::diverged) return {Status::diverged, run.failure};
  if (tip_)
    return {Status::tipped_over, message("chassis tilted", tip_->second, " rad from vertical") +
                                     " at t = " + number_text(tip_->first) + " s"};
  if (!any_sample_ || last_out_)
    return {Status::lost_tracking, "never entered and stayed in the tolerance ball (" +
                                       number_text(config_.tol_lost) + " m, " +
                                       number_text(config_.tol_theta) + " rad)"};
  if (!(rms_pos_settled < config_.tol_lost))
    return {Status::lost_tracking,
            message("RMS position error after settling", rms_pos_settled, " m") + " >= tol " +
                number_text(config_.tol_lost) + " m"};
  return {};
}

std::optional<std::string> runaway(const BodyState& truth, const TrackingErrors& errors,
                                   const MetricsConfig& config) {
  const double pos = std::hypot(errors.x, errors.y), speed = std::hypot(truth.v_x, truth.v_y);
  if (!(pos > config.runaway_pos) && !(speed > config.runaway_speed)) return std::nullopt;
  std::ostringstream why;  // only when it ran away: a stream per sample is 1% of a run
  if (pos > config.runaway_pos)
    why << "ran away: position error " << pos
        << " m beyond metrics.runaway_pos = " << config.runaway_pos << " m";
  else
    why << "ran away: speed of N " << speed
        << " m/s beyond metrics.runaway_speed = " << config.runaway_speed << " m/s";
  return why.str();
}

}  // namespace skidpad
