#include "skidpad/estimation/sensor_models.hpp"

#include <cmath>
#include <numbers>

namespace skidpad {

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
