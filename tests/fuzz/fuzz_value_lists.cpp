// The sweep's lists on arbitrary text: the first line as --mu, each further line as --vary
// (section.key=LIST) and as --shard. Bad input must end in InputError; the grid they make
// must have the size of the product of the lists.
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string_view>

#include "skidpad/app/scenario_io.hpp"
#include "skidpad/study/sweep_grid.hpp"

namespace {

template <class F>
void expect_input_error_or_success(F f) {
  try {
    f();
  } catch (const skidpad::InputError&) {
  } catch (const std::exception& e) {
    std::cerr << "not an InputError: " << e.what() << "\n";
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines;
  for (std::string_view rest(reinterpret_cast<const char*>(data), size); !rest.empty();) {
    const auto nl = rest.find('\n');
    lines.emplace_back(rest.substr(0, nl));
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
  }
  if (lines.empty()) return 0;
  std::vector<double> mu;
  expect_input_error_or_success([&] { mu = skidpad::parse_friction_list(lines[0]); });
  std::vector<skidpad::SweepAxis> axes;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    expect_input_error_or_success([&] { axes.push_back(skidpad::parse_vary(lines[i])); });
    expect_input_error_or_success([&] { skidpad::parse_shard(lines[i]); });
  }
  if (mu.empty()) return 0;
  expect_input_error_or_success([&] {
    const skidpad::SweepGrid grid(mu, axes);
    std::size_t expected = mu.size();
    for (const auto& a : axes) expected *= a.values.size();
    if (grid.size() != expected) std::abort();
    if (grid.size() > 0) grid.values(grid.groups() - 1);
  });
  return 0;
}
