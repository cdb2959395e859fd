// The scenario parser on arbitrary text: the TOML of a scenario file, then after a line
// "----" one --set item a line. Bad input must end in InputError (the CLI's exit 2); any
// other exception would be the CLI's "internal error" and is reported as a crash.
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string_view>

#include "skidpad/app/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view toml = input;
  std::vector<std::string> sets;
  if (const auto at = input.find("\n----\n"); at != std::string_view::npos) {
    toml = input.substr(0, at);
    for (std::string_view rest = input.substr(at + 6); !rest.empty();) {
      const auto nl = rest.find('\n');
      sets.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    }
  }
  try {
    skidpad::parse_scenario(toml, "/nonexistent/fuzz.toml", sets);
  } catch (const skidpad::InputError&) {
  } catch (const std::exception& e) {
    std::cerr << "not an InputError: " << e.what() << "\n";
    std::abort();
  }
  return 0;
}
