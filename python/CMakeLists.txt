# The Python package `skidpad` (pybind11): build/python/skidpad/ holds __init__.py and the
# extension _skidpad; PYTHONPATH=build/python imports it. Debian's /usr/bin/python3 (3.11,
# which python3-dev, python3-numpy and pybind11-dev serve) unless Python_EXECUTABLE says
# otherwise: another python3 first on PATH must not be picked up.
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the skidpad module is built for")
find_package(Python 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(SKIDPAD_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
pybind11_add_module(skidpad_python MODULE src/module.cpp src/scenario_values.cpp)
set_target_properties(skidpad_python PROPERTIES OUTPUT_NAME _skidpad
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/skidpad)
target_compile_options(skidpad_python PRIVATE ${SKIDPAD_WARNINGS})
target_link_libraries(skidpad_python PRIVATE skidpad)
# The pure-Python part, copied beside the extension at each build.
add_custom_command(TARGET skidpad_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/skidpad/__init__.py
          ${CMAKE_CURRENT_BINARY_DIR}/skidpad/__init__.py)
