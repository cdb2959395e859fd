#pragma once
// Scenario files (TOML) and command-line overrides -> a validated Scenario.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "skidpad/app/scenario.hpp"

namespace skidpad {

// Bad input: the message is one line "<file>: <key>: <problem>". The CLI exits with 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads `file`, applies each "section.key=value" override (the value is TOML; a bare word
// is a string), checks every key is known and every value has the right type, validates.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});

// The same from the text of a scenario file; `file` names it in messages, and relative
// paths in it (mujoco.model, reference.csv) are from its directory.
Scenario parse_scenario(std::string_view toml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides = {});

// Every key a scenario accepts ("controller.te", ...), sorted.
std::vector<std::string> scenario_keys();

// The known key closest to `key` by edit distance, or "" when none is close.
std::string closest_key(const std::string& key);

}  // namespace skidpad
