// EkfEstimator on a synthetic straight roll: which IMU samples fuse the encoders
// (estimator.encoder_period) and what the longer window measures.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skidpad/estimation/ekf_estimator.hpp"

namespace skidpad {
namespace {

constexpr double imu_dt = 0.002;  // lab's IMU [s]
constexpr double speed = 0.8;     // forward speed of N [m/s]

// Runs 200 IMU samples of a robot rolling straight at `speed`, encoders latched at 1 kHz
// (floor of angle cpr / 2 pi); returns the samples at which the estimator's v_y variance fell
// (an encoder reading was fused: the prediction alone only grows it) and the final v_y.
std::pair<std::vector<int>, double> roll(double encoder_period) {
  EstimatorConfig config;
  config.encoder_period = encoder_period;
  const SensorsConfig sensors = sensor_profile(SensorProfile::lab);
  const EncoderGeometry geometry;
  BodyState initial;
  initial.v_y = speed;
  EncoderCounts counts;
  GaussianSource noise(1);
  EkfEstimator est(config, sensors, EkfModel{}, geometry, imu_dt, initial, counts, noise);
  std::vector<int> fused;
  double var = est.P()(4, 4);
  for (int k = 1; k <= 200; ++k) {
    const double t = k * imu_dt, angle = speed * t / geometry.r;  // both wheels [rad]
    const auto c = static_cast<long long>(std::floor(angle * geometry.cpr / (2 * std::numbers::pi)));
    counts.counts = {c, c};
    counts.t = t;
    est.on_imu(ImuInput{}, counts);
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
  for (double period : {0.002, 0.01, 0.02}) EXPECT_NEAR(roll(period).second, speed, 0.1 * quantum) << period;
}

}  // namespace
}  // namespace skidpad
