// EkfEstimator on a synthetic straight roll: which IMU samples fuse the encoders
// (estimator.encoder_period) and what the longer window measures.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "skidpad/estimation/ekf_estimator.hpp"

namespace skidpad {
namespace {

constexpr double imu_dt = 0.002;  // lab's IMU [s]
constexpr double speed = 0.8;     // forward speed of N [m/s]

EncoderCounts counts_at(double t) {
  const EncoderGeometry geometry;
  const double angle = speed * t / geometry.r;  // both wheels [rad]
  const auto c = static_cast<long long>(std::floor(angle * geometry.cpr / (2 * std::numbers::pi)));
  return {{c, c}, t};
}

EkfEstimator estimator(double encoder_period) {
  EstimatorConfig config;
  config.encoder_period = encoder_period;
  BodyState initial;
  initial.v_y = speed;
  GaussianSource noise(1);
  return EkfEstimator(config, sensor_profile(SensorProfile::lab), EkfModel{}, EncoderGeometry{},
                      imu_dt, initial, EncoderCounts{}, noise);
}

// Runs 200 IMU samples of a robot rolling straight at `speed`, encoders latched at 1 kHz
// (floor of angle cpr / 2 pi); returns the samples at which the estimator's v_y variance fell
// (an encoder reading was fused: the prediction alone only grows it) and the final v_y.
std::pair<std::vector<int>, double> roll(double encoder_period) {
  EkfEstimator est = estimator(encoder_period);
  std::vector<int> fused;
  double var = est.P()(4, 4);
  for (int k = 1; k <= 200; ++k) {
    est.on_imu(ImuInput{}, counts_at(k * imu_dt));
    if (est.P()(4, 4) < var) fused.push_back(k);
    var = est.P()(4, 4);
  }
  return {fused, est.x()[4]};
}

// The readings are fused once per period rounded to whole IMU samples (at least one): at
// every sample for a period at or below the IMU's, at every 5th for 10 ms, every 4th for 7 ms.
TEST(EkfEstimator, EncodersAreFusedOncePerEncoderPeriod) {
  for (const auto& [period, every] :
       {std::pair{0.001, 1}, std::pair{0.002, 1}, std::pair{0.01, 5}, std::pair{0.007, 4}}) {
    const auto [fused, v_y] = roll(period);
    ASSERT_EQ(fused.size(), 200u / every) << period;
    for (std::size_t i = 0; i < fused.size(); ++i)
      EXPECT_EQ(fused[i], static_cast<int>((i + 1) * every)) << period;
  }
}

// The window's count difference loses no count (they telescope) and its quantum shrinks
// with the window: the speed estimate after 0.4 s is within a tenth of one 2 ms quantum
// (r 2 pi / cpr / 2 ms = 0.27 m/s) of the truth for every period.
TEST(EkfEstimator, LongerWindowsKeepTheSpeed) {
  const EncoderGeometry geometry;
  const double quantum = geometry.r * 2 * std::numbers::pi / geometry.cpr / imu_dt;
  for (double period : {0.002, 0.01, 0.02})
    EXPECT_NEAR(roll(period).second, speed, 0.1 * quantum) << period;
}

// A count latched between two fused readings is not lost: at rest, both wheels step one
// count at the 2nd sample of a 10 ms window, and the reading at its 5th sample measures that
// count over the window (0.054 m/s), not the last 2 ms's zero difference.
TEST(EkfEstimator, ACountBetweenReadingsIsInTheNextReading) {
  const EncoderGeometry geometry;
  const double window_speed = geometry.r * 2 * std::numbers::pi / geometry.cpr / 0.01;  // [m/s]
  EstimatorConfig config;
  config.encoder_period = 0.01;
  GaussianSource noise(1);
  EkfEstimator est(config, sensor_profile(SensorProfile::lab), EkfModel{}, geometry, imu_dt,
                   BodyState{}, EncoderCounts{}, noise);
  const double v0 = est.x()[4];  // the initial draw, within a few cm/s of rest
  for (int k = 1; k <= 5; ++k) {
    const long long c = k >= 2 ? 1 : 0;
    est.on_imu(ImuInput{}, {{c, c}, k * imu_dt});
    if (k < 5) {
      EXPECT_EQ(est.x()[4], v0) << k;  // nothing fused yet (no acceleration input)
    }
  }
  EXPECT_GT(est.x()[4], 0.5 * window_speed);
  EXPECT_LT(est.x()[4], 1.5 * window_speed);
}

// Slide mode (after a gate reset) ends once the encoders have been accepted for reset_after
// (1 s), timed from the first accepted reading and checked at the readings, whatever the
// period; a gated reading starts it again. Fixes 10 Hz, on time, 1 m off a dead-reckoning
// twin's estimate: gated for 1 s, then the reset, then consistent. 0.5 s after the reset the
// wheels spin 200 counts ahead within one reading's window: that reading is gated, and the
// slide ends reset_after after the next one.
TEST(EkfEstimator, SlideModeEndsAfterResetAfterOfAcceptedReadings) {
  for (double period : {0.002, 0.01, 0.02}) {
    EkfEstimator est = estimator(period), twin = estimator(period);
    long long reset_at = -1, gated_at = -1, ended_at = -1;
    for (int k = 1; k <= 3000 && ended_at < 0; ++k) {
      EncoderCounts c = counts_at(k * imu_dt);
      const long long spin = reset_at > 0 && k >= reset_at + 250 ? 200 : 0;
      est.on_imu(ImuInput{}, {{c.counts[0] + spin, c.counts[1] + spin}, c.t});
      twin.on_imu(ImuInput{}, c);
      if (k % 50 == 0) {
        FixMeasurement fix;
        fix.p = twin.current().p_WM + Eigen::Vector2d(1.0, 0.0);
        est.on_fix(fix, 0.0);
      }
      if (reset_at < 0 && est.counters().gate_resets == 1) reset_at = k;
      if (gated_at < 0 && est.counters().encoders_gated == 1) gated_at = k;
      if (est.counters().slides_ended == 1) ended_at = k;
    }
    ASSERT_GT(reset_at, 0) << period;
    ASSERT_GT(gated_at, reset_at) << period;
    ASSERT_GT(ended_at, gated_at) << period;
    EXPECT_EQ(est.counters().encoders_gated, 1) << period;
    const long long every = std::lround(std::max(1.0, std::round(period / imu_dt)));
    const long long run = std::lround(1.0 / imu_dt);  // reset_after in samples
    EXPECT_GE(ended_at - gated_at, run + every) << period;
    EXPECT_LE(ended_at - gated_at, run + 2 * every) << period;
  }
}

}  // namespace
}  // namespace skidpad
