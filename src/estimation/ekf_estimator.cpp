#include "skidpad/estimation/ekf_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace skidpad {
namespace {

PlanarEkf initial_filter(const EstimatorConfig& c, const SensorsConfig& s, const EkfModel& model,
                         const BodyState& initial, GaussianSource& noise) {
  EkfProcessNoise q;
  q.pose = c.pose_noise;
  q.theta = s.gyro_density;
  q.v_x = c.vx_noise;
  q.v_y = std::hypot(s.accel_density, c.vy_noise);
  q.b_g = std::max(s.gyro_walk, 1e-9);
  q.b_a = std::max(s.accel_walk, 1e-9);
  const double sd[ekf_dim] = {c.init_position, c.init_position, c.init_theta, c.init_velocity,
                              c.init_velocity, std::max(std::abs(s.gyro_bias), 1e-6),
                              std::max(std::abs(s.accel_bias), 1e-4), c.init_encoder_scale};
  EkfCov P0 = EkfCov::Zero();
  EkfState x0;
  x0 << initial.p_WM.x(), initial.p_WM.y(), initial.theta, initial.v_x, initial.v_y, 0.0, 0.0, 0.0;
  for (int i = 0; i < ekf_dim; ++i) {
    P0(i, i) = sd[i] * sd[i];
    if (i < 5) x0[i] += sd[i] * noise();  // the biases' and scale's errors are the sensors' own
  }
  return PlanarEkf(model, q, c.gate, x0, P0);
}

}  // namespace

EkfEstimator::EkfEstimator(const EstimatorConfig& config, const SensorsConfig& sensors,
                           const EkfModel& model, const EncoderGeometry& encoders, double imu_dt,
                           const BodyState& initial, const EncoderCounts& counts0,
                           GaussianSource& noise)
    : imu_dt_(imu_dt),
      l_(model.l),
      enc_(encoders),
      gyro_var_(sensors.gyro_density * sensors.gyro_density / imu_dt),
      slip_(config.encoder_slip),
      encoder_every_(std::max(1LL, std::llround(config.encoder_period / imu_dt))),
      reset_after_(config.reset_after),
      reset_theta_(config.reset_theta),
      reset_velocity_(config.init_velocity),
      slide_noise_(config.slide_noise),
      fusion_(initial_filter(config, sensors, model, initial, noise),
              static_cast<std::size_t>(std::ceil(sensors.fix_latency / imu_dt)) + 2),
      last_counts_(counts0),
      gyro_z_(initial.v_theta / model.l),
      last_mean_omega_(initial.v_theta / model.l) {
  out_ = current();
  out_.a_y = initial.a_y;
  out_.a_theta = initial.a_theta;
}

void EkfEstimator::on_imu(const ImuInput& u, const EncoderCounts& counts) {
  std::optional<EncoderMeasurement> enc;
  if (++samples_since_counts_ >= encoder_every_ && counts.t > last_counts_.t) {
    // Mean wheel speeds over the window since the last fused counts (the differences
    // telescope: no count is lost); each difference carries two quantisation errors,
    // variance step^2 / 6.
    const double T = counts.t - last_counts_.t, step = 2.0 * std::numbers::pi / enc_.cpr;
    const double wl = (counts.counts[0] - last_counts_.counts[0]) * step / T;
    const double wr = (counts.counts[1] - last_counts_.counts[1]) * step / T;
    const double q = enc_.r * enc_.r * step * step / (6.0 * T * T);  // one rim speed [m^2/s^2]
    const double rim_var = q + slip_ * slip_;
    EncoderMeasurement m;
    m.z = {0.5 * enc_.r * (wl + wr), 0.5 * enc_.r * (wr - wl) / enc_.h};
    m.R = Eigen::Matrix2d::Zero();
    m.R(0, 0) = 0.5 * rim_var;
    m.R(1, 1) = 0.5 * rim_var / (enc_.h * enc_.h) + gyro_var_;
    enc = m;
    last_counts_ = counts;
    samples_since_counts_ = 0;
  }
  // The fixes due at this sample arrived before it: fused first, so the step is made once,
  // from their posterior (the same operations as making it, then re-propagating it).
  deliver(fusion_.tick() + 1);
  const bool encoders_accepted = fusion_.step(u, imu_dt_, enc);
  if (!encoders_accepted) ++counters_.encoders_gated;
  // Slide mode ends once the encoders have agreed with the estimate for reset_after: the
  // wheels roll on the ground again. Timed from the first accepted reading, checked at each
  // reading (a gated one starts it again); after a gate reset fused just now, from this step's.
  if (!fusion_.ekf().sliding() || !encoders_accepted) {
    gripping_since_ = -1;
  } else if (enc && gripping_since_ < 0) {
    gripping_since_ = fusion_.tick();
  } else if (enc && (fusion_.tick() - gripping_since_) * imu_dt_ >= reset_after_ - 1e-9) {
    fusion_.end_slide();
    ++counters_.slides_ended;
    gripping_since_ = -1;
  }
  gyro_z_ = u.gyro_z;
  const EkfState& x = fusion_.ekf().x();
  const double omega = u.gyro_z - x[5];
  sum_a_y_ += u.accel_y - x[6] - omega * x[3];
  sum_omega_ += omega;
  ++period_samples_;
}

void EkfEstimator::on_fix(FixMeasurement fix, double latency) {
  fix.tick = fusion_.tick();
  fusion_.keep();
  const long long delay = static_cast<long long>(std::ceil(latency / imu_dt_ - 1e-9));
  pending_.emplace_back(fix.tick + delay, fix);
  deliver(fusion_.tick());
}

void EkfEstimator::deliver(long long by) {
  while (!pending_.empty() && pending_.front().first <= by) {
    const FixMeasurement& fix = pending_.front().second;
    switch (fusion_.fuse(fix)) {
      case FixOutcome::fused:
        ++counters_.fixes_fused;
        gated_since_ = -1;
        break;
      case FixOutcome::gated:
        ++counters_.fixes_gated;
        if (gated_since_ < 0) gated_since_ = fix.tick;
        // Gated for reset_after: the filter will not come back by itself (its covariance
        // says it is right); start again from the fix.
        if (reset_after_ > 0.0 && (fix.tick - gated_since_) * imu_dt_ >= reset_after_ - 1e-9 &&
            fusion_.reset(fix, reset_theta_, reset_velocity_, slide_noise_)) {
          ++counters_.gate_resets;
          gated_since_ = -1;
        }
        break;
      case FixOutcome::too_old: ++counters_.fixes_too_old; break;
    }
    pending_.pop_front();
  }
}

BodyState EkfEstimator::current() const {
  const EkfState& x = fusion_.ekf().x();
  BodyState b;
  b.p_WM = x.head<2>();
  b.theta = x[2];
  b.v_x = x[3];
  b.v_y = x[4];
  b.v_theta = l_ * (gyro_z_ - x[5]);
  return b;
}

BodyState EkfEstimator::sample(double te) {
  const BodyState now = current();
  if (period_samples_ > 0) {
    const double mean_omega = sum_omega_ / period_samples_;
    out_.a_y = sum_a_y_ / period_samples_;
    out_.a_theta = l_ * (mean_omega - last_mean_omega_) / te;
    last_mean_omega_ = mean_omega;
  }
  sum_a_y_ = sum_omega_ = 0.0;
  period_samples_ = 0;
  const double a_y = out_.a_y, a_theta = out_.a_theta;
  out_ = now;
  out_.a_y = a_y;
  out_.a_theta = a_theta;
  return out_;
}

}  // namespace skidpad
