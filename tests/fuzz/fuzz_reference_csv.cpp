// The reference.csv parser on arbitrary bytes; what it accepts must make a valid spline
// profile that evaluates to finite values. Bad input must end in std::invalid_argument.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string_view>

#include "skidpad/app/reference_csv.hpp"
#include "skidpad/core/profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  skidpad::ReferenceSamples r;
  try {
    r = skidpad::parse_reference_csv(text);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const skidpad::Profile p = skidpad::make_spline(r.t, r.v_yr);
  skidpad::validate(p, "reference.v_yr");  // must not throw for accepted samples
  const double t0 = r.t.front(), t1 = r.t.back();
  for (double f : {-0.5, 0.0, 0.3, 0.5, 0.99, 1.0, 2.0}) {
    const skidpad::ProfileValue v = skidpad::evaluate(p, t0 + f * (t1 - t0));
    if (!std::isfinite(v.v)) {
      // A spline through finite points may overflow only when the points themselves are
      // near the largest doubles; anything else is a bug.
      bool huge = false;
      for (double x : r.v_yr) huge = huge || std::abs(x) > 1e300;
      for (std::size_t k = 1; k < r.t.size(); ++k) huge = huge || r.t[k] - r.t[k - 1] < 1e-300;
      if (!huge) {
        std::cerr << "non-finite spline value\n";
        std::abort();
      }
    }
  }
  return 0;
}
