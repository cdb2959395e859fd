#pragma once
// Where a named MJCF sensor's data sits in mjData::sensordata.

#include <mujoco/mujoco.h>

#include <string>

namespace skidpad {

// The sensordata address of sensor `name` of `type`. Throws std::invalid_argument(
// "mujoco.model: <file>: no <type_name> sensor named '<name>'").
int sensor_address(const mjModel* m, const std::string& file, const char* name, mjtSensor type,
                   const char* type_name);

}  // namespace skidpad
