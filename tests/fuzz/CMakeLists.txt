# libFuzzer targets for the input parsers (-DSKIDPAD_FUZZ=ON with clang; scripts/fuzz).
# They link a parsing library built from the MuJoCo-free layers with ASan and UBSan: the
# scenario loader and what its validation calls, the reference CSV, the sweep's lists.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SKIDPAD_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DSKIDPAD_FUZZ=ON ...")
endif()
set(SKIDPAD_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
file(GLOB SKIDPAD_PARSE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/core/*.cpp ${PROJECT_SOURCE_DIR}/src/control/*.cpp
  ${PROJECT_SOURCE_DIR}/src/estimation/*.cpp
  ${PROJECT_SOURCE_DIR}/src/app/scenario*.cpp ${PROJECT_SOURCE_DIR}/src/app/reference_csv.cpp
  ${PROJECT_SOURCE_DIR}/src/app/number_text.cpp
  ${PROJECT_SOURCE_DIR}/src/mujoco/mujoco_config.cpp
  ${PROJECT_SOURCE_DIR}/src/render/render_config.cpp
  ${PROJECT_SOURCE_DIR}/src/study/sweep_grid.cpp)
add_library(skidpad_parse STATIC ${SKIDPAD_PARSE_SOURCES})
target_include_directories(skidpad_parse PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_options(skidpad_parse PRIVATE ${SKIDPAD_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(skidpad_parse PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
target_link_options(skidpad_parse INTERFACE -fsanitize=address,undefined)

foreach(name fuzz_scenario fuzz_reference_csv fuzz_value_lists)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SKIDPAD_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE skidpad_parse)
endforeach()
