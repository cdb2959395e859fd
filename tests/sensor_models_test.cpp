// The Kalibr IMU noise model and the encoder's quantisation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skidpad/estimation/sensor_models.hpp"

namespace skidpad {
namespace {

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
