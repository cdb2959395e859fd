cmake_minimum_required(VERSION 3.25)
project(skidpad VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SKIDPAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SKIDPAD_BUILD_BENCH "Build the Google Benchmark binaries" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

set(SKIDPAD_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict fires on inlined std::string concatenation in optimised builds (a false
# positive fixed in GCC 13, bug 105329); it flags library code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND SKIDPAD_WARNINGS -Wno-restrict)
endif()

# The library: one folder a layer. core/ and control/ are plain C++ and Eigen (no MuJoCo);
# plant/ holds the plant interface and the paper's plant; mujoco/ and render/ are the only
# users of <mujoco/mujoco.h>; app/ is one run (scenario, log, metrics, figure); study/ is
# what runs many (sweeps, merge, compare).
file(GLOB SKIDPAD_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/control/*.cpp src/plant/*.cpp src/mujoco/*.cpp src/render/*.cpp
  src/app/*.cpp src/study/*.cpp)
add_library(skidpad ${SKIDPAD_SOURCES})
add_library(skidpad::skidpad ALIAS skidpad)
target_include_directories(skidpad PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(skidpad PRIVATE ${SKIDPAD_WARNINGS})
# Only the model loader needs the source tree (its fallback for relative model paths); keeping
# the definition off every other file lets their objects be shared between checkouts (ccache).
set_source_files_properties(src/mujoco/model_io.cpp PROPERTIES
  COMPILE_DEFINITIONS SKIDPAD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(skidpad
  PUBLIC Eigen3::Eigen mujoco::mujoco
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json PNG::PNG
          PkgConfig::OSMesa Threads::Threads)

add_executable(skidpad_cli src/cli/main.cpp)
set_target_properties(skidpad_cli PROPERTIES OUTPUT_NAME skidpad)
target_compile_options(skidpad_cli PRIVATE ${SKIDPAD_WARNINGS})
target_link_libraries(skidpad_cli PRIVATE skidpad CLI11::CLI11)

install(TARGETS skidpad skidpad_cli EXPORT skidpadTargets)
install(DIRECTORY include/skidpad DESTINATION include)
install(DIRECTORY models DESTINATION share/skidpad)
install(EXPORT skidpadTargets NAMESPACE skidpad:: DESTINATION lib/cmake/skidpad)

if(SKIDPAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKIDPAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
