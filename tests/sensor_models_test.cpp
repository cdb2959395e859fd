// The Kalibr IMU noise model and the encoder's quantisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "skidpad/estimation/sensor_models.hpp"

namespace skidpad {
namespace {

// The draws are standard normal: Kolmogorov-Smirnov distance to the normal CDF below its
// 1% critical value, and the tails beyond 3 and 4 sigma as often as they should be (the
// ziggurat's tail and wedges are where a sampler goes wrong), for two seeds.
TEST(GaussianSource, DrawsAreStandardNormal) {
  for (std::uint64_t seed : {1u, 2u}) {
    GaussianSource noise(seed);
    const int n = 400000;
    std::vector<double> z(n);
    for (double& v : z) v = noise();
    std::sort(z.begin(), z.end());
    double ks = 0.0;
    for (int i = 0; i < n; ++i) {
      const double cdf = 0.5 * std::erfc(-z[i] / std::numbers::sqrt2);
      ks = std::max({ks, cdf - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - cdf});
    }
    EXPECT_LT(ks, 1.63 / std::sqrt(n)) << seed;
    for (double k : {3.0, 4.0}) {
      const double p = std::erfc(k / std::numbers::sqrt2);  // P(|z| > k)
      const auto beyond =
          std::count_if(z.begin(), z.end(), [k](double v) { return std::abs(v) > k; });
      EXPECT_NEAR(static_cast<double>(beyond), n * p, 4.0 * std::sqrt(n * p)) << seed << " " << k;
    }
  }
}

// Discrete white noise has sigma = density / sqrt(dt), at two rates.
TEST(KalibrAxis, WhiteNoiseSigmaIsDensityOverRootDt) {
  for (double dt : {1e-3, 5e-3}) {
    GaussianSource noise(7);
    KalibrAxis axis(2e-3, 0.0, 0.0);
    const int n = 200000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double r = axis.read(1.0, dt, noise) - 1.0;
      sum += r, sum2 += r * r;
    }
    const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sd, 2e-3 / std::sqrt(dt), 0.01 * 2e-3 / std::sqrt(dt)) << dt;
    EXPECT_NEAR(sum / n, 0.0, 5.0 * sd / std::sqrt(n));
  }
}

// The bias random walk: after T seconds its variance is walk^2 T, whatever the rate; it
// starts at the initial bias.
TEST(KalibrAxis, BiasWalkVarianceGrowsAsWalkSquaredTimesTime) {
  const double walk = 1e-3, T = 10.0;
  for (double dt : {1e-3, 1e-2}) {
    const int runs = 2000, steps = static_cast<int>(T / dt + 0.5);
    GaussianSource noise(3);
    double sum2 = 0.0;
    for (int r = 0; r < runs; ++r) {
      KalibrAxis axis(0.0, walk, 0.5);
      EXPECT_EQ(axis.read(0.0, dt, noise), 0.5);  // first reading: the initial bias
      for (int k = 1; k < steps; ++k) axis.read(0.0, dt, noise);
      sum2 += (axis.bias() - 0.5) * (axis.bias() - 0.5);
    }
    EXPECT_NEAR(sum2 / runs, walk * walk * T, 0.1 * walk * walk * T) << dt;
  }
}

TEST(KalibrAxis, SameSeedSameReadings) {
  GaussianSource a(11), b(11);
  KalibrAxis x(1e-3, 1e-4, 0.01), y(1e-3, 1e-4, 0.01);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(x.read(0.3, 1e-3, a), y.read(0.3, 1e-3, b));
}

TEST(EncoderModel, CountsAreTheFloorOfTheAngle) {
  const EncoderModel e{4096};
  EXPECT_DOUBLE_EQ(e.step(), 2.0 * std::numbers::pi / 4096);
  EXPECT_EQ(e.counts(0.0), 0);
  EXPECT_EQ(e.counts(0.5 * e.step()), 0);
  EXPECT_EQ(e.counts(1.5 * e.step()), 1);
  EXPECT_EQ(e.counts(-0.5 * e.step()), -1);
  EXPECT_EQ(e.counts(2.0 * std::numbers::pi + 1e-9), 4096);
}

}  // namespace
}  // namespace skidpad
