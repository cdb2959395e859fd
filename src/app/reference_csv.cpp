#include "skidpad/app/reference_csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "skidpad/core/checks.hpp"

namespace skidpad {
namespace {

constexpr std::string_view header = "t,v_yr,v_thetar";
constexpr const char* columns[3] = {"t", "v_yr", "v_thetar"};

[[noreturn]] void fail(std::size_t line, const std::string& problem) {
  throw std::invalid_argument("line " + std::to_string(line) + ": " + problem);
}

// What a field looks like in a message: at most 20 characters.
std::string quoted(std::string_view field) {
  return "'" + std::string(field.substr(0, 20)) + (field.size() > 20 ? "...'" : "'");
}

}  // namespace

ReferenceSamples parse_reference_csv(std::string_view text) {
  ReferenceSamples out;
  std::size_t line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      if (line != header)
        fail(1, "the header must be exactly " + std::string(header) + ", got " + quoted(line));
      continue;
    }
    if (line.empty()) fail(line_no, "blank line (rows are three numbers t,v_yr,v_thetar)");
    if (out.t.size() == max_reference_rows)
      fail(line_no, "more than " + std::to_string(max_reference_rows) + " rows");
    double v[3];
    for (int c = 0; c < 3; ++c) {
      const std::size_t comma = line.find(',');
      const std::string_view field = line.substr(0, comma);
      auto where = [&](int column) {
        return "line " + std::to_string(line_no) + ", column " + std::to_string(column + 1) +
               " (" + columns[column] + "): ";
      };
      const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), v[c]);
      if (field.empty() || ec != std::errc() || ptr != field.data() + field.size())
        throw std::invalid_argument(where(c) + "expected a number, got " + quoted(field));
      if (!std::isfinite(v[c]))
        throw std::invalid_argument(where(c) + "must be finite, got " + quoted(field));
      if (c < 2 && comma == std::string_view::npos)
        throw std::invalid_argument(where(c + 1) + "missing (a row has 3 columns)");
      if (c == 2 && comma != std::string_view::npos) fail(line_no, "more than 3 columns");
      line = comma == std::string_view::npos ? std::string_view() : line.substr(comma + 1);
    }
    if (!out.t.empty() && !(v[0] > out.t.back()))
      throw std::invalid_argument("line " + std::to_string(line_no) + ", column 1 (t): " +
                                  "must increase strictly (" + number_text(v[0]) + " after " +
                                  number_text(out.t.back()) + ")");
    out.t.push_back(v[0]);
    out.v_yr.push_back(v[1]);
    out.v_thetar.push_back(v[2]);
  }
  if (line_no == 0) fail(1, "empty file (expected the header " + std::string(header) + ")");
  if (out.t.size() < 2)
    fail(line_no, "at least 2 rows are needed, got " + std::to_string(out.t.size()));
  return out;
}

}  // namespace skidpad
