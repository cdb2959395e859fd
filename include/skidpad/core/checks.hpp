#pragma once
// The checks every configuration's validate() makes, in one form:
// std::invalid_argument("<key>: <problem> (<value>)"), values in shortest round-trip form.

#include <string>

namespace skidpad {

// A number in shortest round-trip form ("0.1", "30", "0.06083333333333333", "1e-300").
std::string number_text(double x);

[[noreturn]] void fail_value(const std::string& key, const std::string& problem, double value);

void require_finite(const std::string& key, double value);
void require_positive(const std::string& key, double value);      // finite and > 0
void require_non_negative(const std::string& key, double value);  // finite and >= 0
// lo <= value <= hi (finite); `unit` follows the bounds in the message ("s", "").
void require_in(const std::string& key, double value, double lo, double hi,
                const std::string& unit = "");

// step divides period to within rounding: period / step is a whole number >= 1.
bool divides(double step, double period);
// Throws "<step_key>: must divide <period_key> (<step_key> = a, <period_key> = b)".
void require_divides(const std::string& step_key, double step, const std::string& period_key,
                     double period);

}  // namespace skidpad
