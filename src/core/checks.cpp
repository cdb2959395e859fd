#include "skidpad/core/checks.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace skidpad {

std::string number_text(double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

void fail_value(const std::string& key, const std::string& problem, double value) {
  throw std::invalid_argument(key + ": " + problem + " (" + number_text(value) + ")");
}

void require_finite(const std::string& key, double value) {
  if (!std::isfinite(value)) fail_value(key, "must be finite", value);
}

void require_positive(const std::string& key, double value) {
  if (!std::isfinite(value) || value <= 0.0) fail_value(key, "must be finite and > 0", value);
}

void require_non_negative(const std::string& key, double value) {
  if (!std::isfinite(value) || value < 0.0) fail_value(key, "must be finite and >= 0", value);
}

void require_in(const std::string& key, double value, double lo, double hi,
                const std::string& unit) {
  if (!(value >= lo && value <= hi))
    fail_value(key, "must be in [" + number_text(lo) + ", " + number_text(hi) + "]" +
                        (unit.empty() ? "" : " " + unit),
               value);
}

bool divides(double step, double period) {
  const double q = period / step;
  return std::isfinite(q) && q >= 1.0 - 1e-9 && std::abs(q - std::round(q)) <= 1e-9 * q;
}

void require_divides(const std::string& step_key, double step, const std::string& period_key,
                     double period) {
  if (!divides(step, period)) {
    const auto name = [](const std::string& key) { return key.substr(key.rfind('.') + 1); };
    throw std::invalid_argument(step_key + ": must divide " + period_key + " (" + name(step_key) +
                                " = " + number_text(step) + ", " + name(period_key) + " = " +
                                number_text(period) + ")");
  }
}

}  // namespace skidpad
