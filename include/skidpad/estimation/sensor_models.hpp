#pragma once
// Noise models of real sensors, applied to exact readings: MuJoCo 2.2.2's own sensor `noise`
// attribute is not enough (white only, no bias, no quantisation) and later versions drop it.

#include <cstdint>
#include <random>

namespace skidpad {

// Standard normal draws from one seeded generator: same seed, same sequence (on any standard
// library: the Mersenne Twister is specified, std::normal_distribution is not). The ziggurat
// method (Marsaglia and Tsang 2000, with Doornik's 2005 independent layer index): one 64-bit
// draw per sample 99% of the time, against two, a log and a square root for Marsaglia's polar
// method.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : rng_(seed) {}
  double operator()();

 private:
  std::mt19937_64 rng_;
};

// One IMU axis, Kalibr's noise model: reading = truth + bias + white, where the white noise
// of density `density` [u/sqrt(Hz)] is sampled with sigma_d = density / sqrt(dt), and the
// bias starts at `bias0` [u] and walks with density `walk` [u/s/sqrt(Hz)]:
// b_{k+1} = b_k + walk * sqrt(dt) * n_k. u is the axis' unit (rad/s, m/s^2).
class KalibrAxis {
 public:
  KalibrAxis(double density, double walk, double bias0)
      : density_(density), walk_(walk), bias_(bias0) {}
  // The reading of one sample taken dt [s] after the previous; advances the bias.
  double read(double truth, double dt, GaussianSource& noise);
  double bias() const { return bias_; }  // bias of the last reading [u]

 private:
  const double density_, walk_;
  double bias_;
};

// An incremental encoder of `cpr` counts per revolution: the count is the angle's floor.
struct EncoderModel {
  int cpr = 4096;
  long long counts(double angle) const;  // angle [rad] -> counts [-]
  double step() const;                   // one count [rad]
};

}  // namespace skidpad
