#include "skidpad/estimation/delayed_fusion.hpp"

#include <algorithm>

namespace skidpad {

DelayedFusion::DelayedFusion(const PlanarEkf& ekf, std::size_t capacity)
    : ekf_(ekf), history_(std::max<std::size_t>(capacity, 1)) {}

bool DelayedFusion::step(const ImuInput& u, double dt,
                         const std::optional<EncoderMeasurement>& enc) {
  ekf_.predict(u, dt);
  const bool accepted = !enc || ekf_.update_encoders(enc->z, enc->R, u);
  ++tick_;
  oldest_ = std::max<long long>(oldest_, tick_ - static_cast<long long>(history_.size()) + 1);
  Step& s = at(tick_);
  s.tick = tick_, s.u = u, s.dt = dt, s.enc = enc, s.slide = ekf_.slide_noise(), s.kept = false;
  return accepted;
}

void DelayedFusion::keep() {
  Step& s = at(tick_);
  s.tick = tick_, s.kept = true, s.x = ekf_.x(), s.P = ekf_.P();
}

FixOutcome DelayedFusion::fuse(const FixMeasurement& fix) {
  if (!held(fix.tick)) return FixOutcome::too_old;
  const Step& base = at(fix.tick);
  const EkfState x_now = ekf_.x();
  const EkfCov P_now = ekf_.P();
  ekf_.set(base.x, base.P);
  if (!ekf_.update_fix(fix.p, fix.sigma, fix.heading, fix.heading_sigma)) {
    ekf_.set(x_now, P_now);
    return FixOutcome::gated;
  }
  propagate_from(fix.tick);
  return FixOutcome::fused;
}

bool DelayedFusion::reset(const FixMeasurement& fix, double theta_sigma, double v_sigma,
                          double slide_noise) {
  if (!held(fix.tick)) return false;
  const Step& base = at(fix.tick);
  ekf_.set(base.x, base.P);
  ekf_.reset_to_fix(fix.p, fix.sigma, fix.heading, fix.heading_sigma, theta_sigma, v_sigma);
  propagate_from(fix.tick, slide_noise);
  return true;
}

void DelayedFusion::propagate_from(long long tick, std::optional<double> slide) {
  const double next_mode = slide.value_or(ekf_.slide_noise());
  at(tick).x = ekf_.x(), at(tick).P = ekf_.P();
  for (long long k = tick + 1; k <= tick_; ++k) {
    Step& s = at(k);
    if (slide) s.slide = *slide;
    ekf_.set_slide(s.slide);
    ekf_.predict(s.u, s.dt);
    if (s.enc) ekf_.update_encoders(s.enc->z, s.enc->R, s.u);
    if (s.kept) s.x = ekf_.x(), s.P = ekf_.P();
  }
  ekf_.set_slide(next_mode);
}

}  // namespace skidpad
