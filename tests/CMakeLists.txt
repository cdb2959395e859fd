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
