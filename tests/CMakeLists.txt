find_package(GTest REQUIRED)
include(GoogleTest)

# One test file per unit: tests/<unit>_test.cpp becomes the executable <unit>_test.
function(skidpad_test name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SKIDPAD_WARNINGS})
  target_link_libraries(${name} PRIVATE skidpad GTest::gtest GTest::gtest_main PNG::PNG)
  target_compile_definitions(${name} PRIVATE
    SKIDPAD_BINARY="$<TARGET_FILE:skidpad_cli>" SKIDPAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} skidpad_cli)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB SKIDPAD_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(file IN LISTS SKIDPAD_TEST_FILES)
  get_filename_component(name ${file} NAME_WE)
  skidpad_test(${name})
endforeach()

# The installed CMake package and a consumer of it (package_test.cmake).
set(SKIDPAD_TEST_LAUNCHER)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(SKIDPAD_TEST_LAUNCHER -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME Package.InstallAndConsume
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_test ${SKIDPAD_TEST_LAUNCHER}
          "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(Package.InstallAndConsume PROPERTIES TIMEOUT 300 LABELS package)

# The Python package's pytest suite, one ctest a file (tests/python/test_<unit>.py), with the
# interpreter the module was built for. pytest exits 5 when it collects no test: that fails
# here as any other non-zero status would, so an emptied or misnamed file cannot pass.
if(SKIDPAD_BUILD_PYTHON)
  file(GLOB SKIDPAD_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS SKIDPAD_PYTEST_FILES)
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME Python.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --strict-markers ${file})
    set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${SKIDPAD_PYTHON_DIR};SKIDPAD_SOURCE_DIR=${PROJECT_SOURCE_DIR};SKIDPAD_BINARY=$<TARGET_FILE:skidpad_cli>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# scripts/slurm-sweep.sh on a one-node Slurm the test starts (tests/slurm_test.sh); skipped,
# with the reason, when not root or Slurm is not installed.
add_test(NAME Slurm.SweepArrayMergeAndRecovery
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:skidpad_cli>)
set_tests_properties(Slurm.SweepArrayMergeAndRecovery PROPERTIES LABELS slurm TIMEOUT 300
  SKIP_RETURN_CODE 77)
