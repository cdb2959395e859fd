find_package(benchmark REQUIRED)

# One binary a benchmark file: bench/<name>_bench.cpp becomes <name>_bench.
file(GLOB SKIDPAD_BENCH_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(file IN LISTS SKIDPAD_BENCH_FILES)
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file})
  target_compile_options(${name} PRIVATE ${SKIDPAD_WARNINGS})
  target_link_libraries(${name} PRIVATE skidpad benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SKIDPAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKIDPAD_BINARY="$<TARGET_FILE:skidpad_cli>")
endforeach()
