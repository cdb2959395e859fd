#pragma once
// The one form of a gain-condition error: "<key>.<field>: <what>", e.g.
// "controller.smc1.phi: te k / phi < 2 violated: ... (values)".

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace skidpad {

[[noreturn]] inline void fail_gain(std::string_view key, std::string_view field,
                                   std::string_view what) {
  std::string msg(key);
  msg += '.';
  msg += field;
  msg += ": ";
  msg += what;
  throw std::invalid_argument(msg);
}

// The decay rate c of s on sigma = ds + c s = 0 (super-twisting, smc1) must be positive.
inline void require_sigma_decay(std::string_view key, double c) {
  if (std::isfinite(c) && c > 0.0) return;
  std::ostringstream os;
  os << "c > 0 violated: s must decay on sigma = 0 (c = " << c << ")";
  fail_gain(key, "c", os.str());
}

}  // namespace skidpad
