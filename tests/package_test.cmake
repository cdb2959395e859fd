# The installed CMake package, as a new user meets it: `cmake --install` into a fresh prefix,
# a project of its own with find_package(skidpad) building a C++ controller (tests/package),
# then that program and the installed CLI run from an unrelated directory, where models and
# scenarios can only come from the prefix.
#   cmake -DBUILD=<skidpad build dir> -DSOURCE=<tests/package> -DWORK=<scratch dir>
#         [-DLAUNCHER=ccache] [-DCXX_FLAGS=...] [-DLINKER_FLAGS=...] -P package_test.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
file(MAKE_DIRECTORY ${WORK}/elsewhere)

function(run)  # runs the command, fails the test unless it exits 0; output in `out`
  cmake_parse_arguments(R "" "DIR" "COMMAND" ${ARGN})
  execute_process(COMMAND ${R_COMMAND} WORKING_DIRECTORY ${R_DIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${R_COMMAND}: exit ${rc}\n${o}\n${e}")
  endif()
  set(out "${o}" PARENT_SCOPE)
endfunction()

function(expect text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "expected /${regex}/ in:\n${text}")
  endif()
endfunction()

run(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix} DIR ${WORK})
file(GLOB config ${prefix}/lib*/cmake/skidpad/skidpadConfig*.cmake)
list(LENGTH config n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected skidpadConfig.cmake and skidpadConfigVersion.cmake: ${config}")
endif()

set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
# The library's own compile and link flags (a sanitizer build's consumer links its runtime).
run(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/consumer -DCMAKE_BUILD_TYPE=Release
            -DCMAKE_PREFIX_PATH=${prefix} ${launcher} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
            "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}" DIR ${WORK})
run(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer -j2 DIR ${WORK})
run(COMMAND ${CMAKE_COMMAND} --install ${WORK}/consumer --prefix ${prefix} DIR ${WORK})

run(COMMAND ${prefix}/bin/skidpad --version DIR ${WORK}/elsewhere)
expect("${out}" "^skidpad [0-9]+\\.[0-9]+\\.[0-9]+ \\(MuJoCo 2\\.[0-9]+\\.[0-9]+\\)\n$")

# The controller of its own, on both plants; the scenario and the model from the prefix.
run(COMMAND ${prefix}/bin/pd_sliding DIR ${WORK}/elsewhere)
message("${out}")
expect("${out}" "scenario ${prefix}/share/skidpad/scenarios/paper-circle.toml\n")
expect("${out}" "model ${prefix}/share/skidpad/models/unicycle.xml\n")
foreach(plant paper mujoco)
  string(REGEX MATCH "${plant} pd-sliding ok rms_settled_m ([^\n]+)" line "${out}")
  if(NOT line OR NOT CMAKE_MATCH_1 LESS 0.01)  # tracks the circle within 1 cm after 15 s
    message(FATAL_ERROR "${plant}: expected an ok run within 1 cm:\n${out}")
  endif()
endforeach()

# The installed CLI finds the installed scenario too.
run(COMMAND ${prefix}/bin/skidpad run scenarios/paper-circle.toml --plant mujoco
            --set simulation.duration=16 --out ${WORK}/elsewhere/run DIR ${WORK}/elsewhere)
if(NOT EXISTS ${WORK}/elsewhere/run/metrics.json)
  message(FATAL_ERROR "no metrics.json:\n${out}")
endif()
