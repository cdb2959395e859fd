#include "skidpad/estimation/sensor_models.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace skidpad {
namespace {

// The ziggurat of the standard normal density f(x) = exp(-x^2 / 2) in 128 layers of equal
// area V: layer i spans [0, x[i]) (x[0] = V / f(R) for the base with its tail), x[1] = R.
struct Ziggurat {
  static constexpr int layers = 128;
  static constexpr double R = 3.442619855899;         // start of the tail
  static constexpr double V = 9.91256303526217e-3;    // area of a layer
  std::array<double, layers + 1> x{};
  std::array<double, layers> ratio{};  // x[i + 1] / x[i]: below it a draw is inside f

  Ziggurat() {
    double f = std::exp(-0.5 * R * R);
    x[0] = V / f, x[1] = R, x[layers] = 0.0;
    for (int i = 2; i < layers; ++i) {
      x[i] = std::sqrt(-2.0 * std::log(V / x[i - 1] + f));
      f = std::exp(-0.5 * x[i] * x[i]);
    }
    for (int i = 0; i < layers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

// Built on first use, so that a draw during another file's static initialisation sees it.
const Ziggurat& ziggurat() {
  static const Ziggurat z;
  return z;
}

// A uniform draw in (0, 1] from the top 53 bits.
double uniform_open0(std::uint64_t bits) { return static_cast<double>((bits >> 11) + 1) * 0x1p-53; }

}  // namespace

double GaussianSource::operator()() {
  const Ziggurat& zig = ziggurat();
  for (;;) {
    const std::uint64_t bits = rng_();
    const int i = static_cast<int>(bits & (Ziggurat::layers - 1));  // low bits: the layer
    const double u = 2.0 * static_cast<double>(bits >> 11) * 0x1p-53 - 1.0;  // [-1, 1)
    if (std::abs(u) < zig.ratio[i]) return u * zig.x[i];  // inside the layer's core
    if (i == 0) {  // the tail beyond R (Marsaglia 1964)
      double t, y;
      do {
        t = std::log(uniform_open0(rng_())) / Ziggurat::R;
        y = std::log(uniform_open0(rng_()));
      } while (-2.0 * y < t * t);
      return u < 0.0 ? t - Ziggurat::R : Ziggurat::R - t;
    }
    // The wedge between x[i + 1] and x[i]: accept under f.
    const double x = u * zig.x[i];
    const double f0 = std::exp(-0.5 * (zig.x[i] * zig.x[i] - x * x));
    const double f1 = std::exp(-0.5 * (zig.x[i + 1] * zig.x[i + 1] - x * x));
    if (f1 + uniform_open0(rng_()) * (f0 - f1) < 1.0) return x;
  }
}

double KalibrAxis::read(double truth, double dt, GaussianSource& noise) {
  double reading = truth + bias_;
  if (density_ > 0.0) reading += density_ / std::sqrt(dt) * noise();
  if (walk_ > 0.0) bias_ += walk_ * std::sqrt(dt) * noise();
  return reading;
}

long long EncoderModel::counts(double angle) const {
  return static_cast<long long>(std::floor(angle / step()));
}

double EncoderModel::step() const { return 2.0 * std::numbers::pi / cpr; }

}  // namespace skidpad
