#pragma once
// The versions a build carries: skidpad's own (the CMake project's) and MuJoCo's.

#include <string>

namespace skidpad {

// skidpad's version, "MAJOR.MINOR.PATCH" (CMakeLists.txt's project()).
const char* version();
// The MuJoCo library linked at run time ("2.2.2", from mj_versionString()).
std::string mujoco_version();
// One line: "skidpad 0.1.0 (MuJoCo 2.2.2)".
std::string version_line();

}  // namespace skidpad
