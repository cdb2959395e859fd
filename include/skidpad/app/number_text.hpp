#pragma once
// Numbers as text for files people read and programs parse back.

#include <string>

#include "skidpad/core/checks.hpp"  // number_text

namespace skidpad {

// The shortest decimal within `within` of x ("0.3" for 0.30000000000000004 within 1e-12);
// x's round-trip form when none shorter is that close. within >= 0.
std::string decimal_text(double x, double within);

}  // namespace skidpad
