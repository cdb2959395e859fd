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
option(SKIDPAD_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(SKIDPAD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(Deflate REQUIRED IMPORTED_TARGET libdeflate)  # PNG frames' deflate
find_package(Freetype REQUIRED)  # the text of figures (plot/)

set(SKIDPAD_WARNINGS -Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict fires on inlined std::string concatenation in optimised builds (a false
# positive fixed in GCC 13, bug 105329); it flags library code, not ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND SKIDPAD_WARNINGS -Wno-restrict)
endif()

# The library: one folder a layer. core/, control/ and estimation/ (sensor noise models, the
# EKF) are plain C++ and Eigen (no MuJoCo);
# plant/ holds the plant interface and the paper's plant; mujoco/ and render/ are the only
# users of <mujoco/mujoco.h>; plot/ draws figures (axes, curves, text); app/ is one run
# (scenario, log, metrics, figure); study/ is what runs many (sweeps, merge, compare).
file(GLOB SKIDPAD_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/control/*.cpp src/plant/*.cpp src/estimation/*.cpp src/mujoco/*.cpp src/render/*.cpp
  src/plot/*.cpp src/app/*.cpp src/study/*.cpp)
add_library(skidpad ${SKIDPAD_SOURCES})
add_library(skidpad::skidpad ALIAS skidpad)
target_include_directories(skidpad PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(skidpad PRIVATE ${SKIDPAD_WARNINGS})
# Only the model loader needs the source tree (its fallback for relative model paths); keeping
# the definition off every other file lets their objects be shared between checkouts (ccache).
# It picks the source tree for binaries under the build tree, else the installed data.
include(GNUInstallDirs)
set_source_files_properties(src/mujoco/model_io.cpp PROPERTIES COMPILE_DEFINITIONS
  "SKIDPAD_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\";SKIDPAD_BINARY_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";SKIDPAD_INSTALL_DATADIR=\"${CMAKE_INSTALL_FULL_DATADIR}/skidpad\"")
set_source_files_properties(src/app/version.cpp PROPERTIES
  COMPILE_DEFINITIONS SKIDPAD_VERSION="${PROJECT_VERSION}")
# Position-independent so that the Python module (a shared object) can link it; without
# semantic interposition GCC still inlines across the library's own functions.
set_target_properties(skidpad PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skidpad PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
target_link_libraries(skidpad
  PUBLIC Eigen3::Eigen mujoco::mujoco nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus PNG::PNG PkgConfig::Deflate Freetype::Freetype Threads::Threads ${CMAKE_DL_LIBS})
# OSMesa's headers only: the library is loaded when a process first renders (gl_context.cpp).
target_include_directories(skidpad PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMesa,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(skidpad_cli src/cli/main.cpp)
set_target_properties(skidpad_cli PROPERTIES OUTPUT_NAME skidpad)
target_compile_options(skidpad_cli PRIVATE ${SKIDPAD_WARNINGS})
target_link_libraries(skidpad_cli PRIVATE skidpad CLI11::CLI11)

# The CMake package: find_package(skidpad) then target_link_libraries(app skidpad::skidpad)
# (docs/cpp-controller.md). The config finds what the static library's users link.
install(TARGETS skidpad skidpad_cli EXPORT skidpadTargets)
install(DIRECTORY include/skidpad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/skidpad)
set(SKIDPAD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/skidpad)
install(EXPORT skidpadTargets NAMESPACE skidpad:: DESTINATION ${SKIDPAD_CMAKE_DIR})
file(RELATIVE_PATH SKIDPAD_CONFIG_TO_DATA ${CMAKE_INSTALL_FULL_LIBDIR}/cmake/skidpad
     ${CMAKE_INSTALL_FULL_DATADIR}/skidpad)
file(CONFIGURE OUTPUT skidpadConfig.cmake CONTENT [[
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.4 NO_MODULE)
find_dependency(mujoco 2.2)
find_dependency(nlohmann_json 3.10)
find_dependency(tomlplusplus)
find_dependency(PNG)
find_dependency(Freetype)
find_dependency(Threads)
find_dependency(PkgConfig)
pkg_check_modules(Deflate REQUIRED IMPORTED_TARGET libdeflate)
include("${CMAKE_CURRENT_LIST_DIR}/skidpadTargets.cmake")
# The installed models/ and scenarios/ (the library also finds them itself).
get_filename_component(skidpad_DATA_DIR "${CMAKE_CURRENT_LIST_DIR}/@SKIDPAD_CONFIG_TO_DATA@" ABSOLUTE)
]] @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(skidpadConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/skidpadConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/skidpadConfigVersion.cmake
        DESTINATION ${SKIDPAD_CMAKE_DIR})

if(SKIDPAD_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SKIDPAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKIDPAD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SKIDPAD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
