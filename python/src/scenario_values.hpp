#pragma once
// Every scenario key's value, for attribute access from Python (scenario.controller.te).

#include <pybind11/pybind11.h>

#include <string>

#include "skidpad/app/scenario.hpp"

namespace skidpad::python {

// The value the loaded scenario holds for `key` (a key of scenario_keys()): numbers as
// float (int where TOML takes a whole number), words as str, [x, y, z] and per-channel
// pairs as tuples, tables as dicts; None for what is unset. Throws std::out_of_range for a
// key this table does not know (tests/python/test_scenario.py checks every key is known).
pybind11::object scenario_value(const Scenario& s, const std::string& key);

}  // namespace skidpad::python
