#pragma once
// Fusion of late measurements: the EKF keeps a short history of its steps (inputs and
// measurements, and the posteriors of the steps a fix was sampled at); a position fix sampled
// at an earlier step is applied to that step's posterior and the steps since are
// re-propagated with their own inputs and encoder measurements. The result equals processing
// the fix at its sampling time.

#include <cstddef>
#include <optional>
#include <vector>

#include "skidpad/estimation/planar_ekf.hpp"

namespace skidpad {

struct EncoderMeasurement {
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  // (v_y [m/s], omega [rad/s])
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
};

struct FixMeasurement {
  long long tick = 0;                           // the filter step it was sampled at
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // fix site, world [m]
  double sigma = 0.01;                          // per axis [m]
  double heading = 0.0;                         // [rad], when heading_sigma > 0
  double heading_sigma = 0.0;                   // 0: no heading
};

enum class FixOutcome { fused, gated, too_old };

class DelayedFusion {
 public:
  // `capacity`: how many past steps are kept (a fix older than that is dropped as too_old).
  DelayedFusion(const PlanarEkf& ekf, std::size_t capacity);

  // One filter step (tick = previous tick + 1): predict over dt with u, then the encoders if
  // any. Returns whether the encoder measurement was accepted (true when none).
  bool step(const ImuInput& u, double dt, const std::optional<EncoderMeasurement>& enc);
  // A fix was sampled at tick(): keeps this step's posterior (the filter's now) for fuse and
  // reset, and re-propagations keep it up to date while it is in the history.
  void keep();
  // A fix sampled at fix.tick <= tick(), a kept step; re-propagates the steps after it.
  // too_old: older than the history (or its step not kept).
  FixOutcome fuse(const FixMeasurement& fix);
  // A gate reset (PlanarEkf::reset_to_fix) at the fix's sampling step, re-propagated in
  // slide mode of density slide_noise (0: none); false when the fix is too old.
  bool reset(const FixMeasurement& fix, double theta_sigma, double v_sigma, double slide_noise);
  // Leaves slide mode from the next step on.
  void end_slide() { ekf_.set_slide(0.0); }

  long long tick() const { return tick_; }
  const PlanarEkf& ekf() const { return ekf_; }

 private:
  struct Step {
    long long tick = 0;
    ImuInput u;
    double dt = 0.0;
    std::optional<EncoderMeasurement> enc;
    double slide = 0.0;  // the slide mode's density it is made in (0: not sliding)
    bool kept = false;   // x and P hold the posterior after this step
    EkfState x;
    EkfCov P;
  };
  Step& at(long long tick) { return history_[static_cast<std::size_t>(tick) % history_.size()]; }
  // Whether the posterior of `tick` is at hand.
  bool held(long long tick) { return tick >= oldest_ && tick <= tick_ && at(tick).kept; }
  // Stores the filter as the posterior of `tick` and re-propagates the steps after it, each
  // in its own slide mode, or all in slide mode of density `slide` if given (a gate reset);
  // the filter is left in the mode of the next step.
  void propagate_from(long long tick, std::optional<double> slide = std::nullopt);

  PlanarEkf ekf_;
  std::vector<Step> history_;  // ring buffer indexed by tick
  long long tick_ = 0;
  long long oldest_ = 0;       // oldest tick still in the history
};

}  // namespace skidpad
