# A program of a skidpad user's own, built against an installed skidpad: the way to add a
# controller in C++ (docs/cpp-controller.md). tests/package_test.cmake builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(skidpad_consumer LANGUAGES CXX)

find_package(skidpad 0.1 REQUIRED)

add_executable(pd_sliding pd_sliding.cpp)
target_compile_features(pd_sliding PRIVATE cxx_std_20)
target_link_libraries(pd_sliding PRIVATE skidpad::skidpad)
install(TARGETS pd_sliding)
