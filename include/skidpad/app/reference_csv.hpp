#pragma once
// The reference.csv format: the header line exactly "t,v_yr,v_thetar", then one row a line
// of three numbers (time [s], v_yr [m/s], v_thetar [m/s]), t strictly increasing, at least
// 2 and at most max_reference_rows rows; a final newline (and CR LF line ends) allowed,
// nothing else: no blank lines, spaces, extra columns or trailing text.

#include <cstddef>
#include <string_view>
#include <vector>

namespace skidpad {

inline constexpr std::size_t max_reference_rows = 1'000'000;

struct ReferenceSamples {
  std::vector<double> t, v_yr, v_thetar;  // [s], [m/s], [m/s]
};

// Throws std::invalid_argument("line <n>, column <c> (<name>): <problem>"), or "line <n>:
// <problem>" for a problem with the whole line.
ReferenceSamples parse_reference_csv(std::string_view text);

}  // namespace skidpad
