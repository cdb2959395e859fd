#include "skidpad/app/version.hpp"

#include <mujoco/mujoco.h>

namespace skidpad {

const char* version() { return SKIDPAD_VERSION; }

std::string mujoco_version() { return mj_versionString(); }

std::string version_line() {
  return std::string("skidpad ") + version() + " (MuJoCo " + mujoco_version() + ")";
}

}  // namespace skidpad
