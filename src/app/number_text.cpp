#include "skidpad/app/number_text.hpp"

#include <charconv>
#include <cmath>

namespace skidpad {

std::string decimal_text(double x, double within) {
  char buf[400];
  for (int decimals = 0; decimals <= 20; ++decimals) {  // fewest digits after the point first
    const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
    double y = 0.0;
    std::from_chars(buf, res.ptr, y);
    if (std::abs(y - x) <= within) return number_text(y + 0.0);  // + 0.0: no "-0"
  }
  return number_text(x);
}

}  // namespace skidpad
