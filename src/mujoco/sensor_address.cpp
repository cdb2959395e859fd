#include "skidpad/mujoco/sensor_address.hpp"

#include <stdexcept>

namespace skidpad {

int sensor_address(const mjModel* m, const std::string& file, const char* name, mjtSensor type,
                   const char* type_name) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name);
  if (id < 0 || m->sensor_type[id] != type)
    throw std::invalid_argument("mujoco.model: " + file + ": no " + type_name +
                                " sensor named '" + name + "'");
  return m->sensor_adr[id];
}

}  // namespace skidpad
