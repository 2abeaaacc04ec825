# Installs the framework into a temporary prefix, builds tests/out_of_tree/plugin against it
# with find_package(manip), loads the result through MANIP_PLUGIN_PATH with the installed
# `manip` tool, and runs the project's conformance test: the installed planner suite
# (manip/testing/planner_suite.hpp) against hello_planner, with the installed first-party
# plugins in the other roles. With the benchmarks built, the installed manip-bench compares
# hello_planner by name with rrt_connect, on the installed default config and scenarios, alone
# and as a campaign of two shards (the installed manip-bench-campaign).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/manip/testing/planner_suite.hpp)
  message(FATAL_ERROR "the conformance kit (manip/testing/) was not installed")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/out_of_tree/plugin -B ${WORK_DIR}/build -G Ninja
    -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${CMAKE_COMMAND} -E env MANIP_PLUGIN_PATH=${WORK_DIR}/build ${prefix}/bin/manip plugins)
if(NOT last_output MATCHES "planner +hello_planner +[0-9]+ ")
  message(FATAL_ERROR "the out-of-tree plugin was not listed:\n${last_output}")
endif()
# The installed tool finds the installed first-party plugins without any path set.
run(${prefix}/bin/manip plugins)
message(STATUS "${last_output}")
# The project's own test (its add_test): the installed conformance suite against hello_planner.
run(${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/build --output-on-failure)
message(STATUS "${last_output}")

if(WITH_BENCH)
  set(scenarios ${WORK_DIR}/scenarios)
  file(COPY ${prefix}/share/manip/benchmarks/scenarios/square4.yaml
            ${prefix}/share/manip/benchmarks/scenarios/game_move2.yaml DESTINATION ${scenarios})
  set(bench_args --scenarios ${scenarios} --planners rrt_connect,hello_planner --runs 2
      --time-limit 2)
  # Its defaults are the installed ones, not the source tree's.
  run(${prefix}/bin/manip-bench --help)
  string(FIND "${last_output}" "${prefix}/share/manip/config/handeye_sim.yaml" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "the installed manip-bench does not default to the installed config:\n${last_output}")
  endif()
  run(${CMAKE_COMMAND} -E env MANIP_PLUGIN_PATH=${WORK_DIR}/build ${prefix}/bin/manip-bench ${bench_args})
  foreach(row "rrt_connect/sat2d +ALL " "hello_planner/sat2d +ALL ")
    if(NOT last_output MATCHES "${row}")
      message(FATAL_ERROR "no row '${row}' in the installed manip-bench's table:\n${last_output}")
    endif()
  endforeach()
  message(STATUS "${last_output}")
  run(${CMAKE_COMMAND} -E env MANIP_PLUGIN_PATH=${WORK_DIR}/build ${prefix}/bin/manip-bench-campaign
      --shards 2 --out ${WORK_DIR}/campaign -- ${bench_args})
  file(READ ${WORK_DIR}/campaign/results.md merged)
  foreach(row "| rrt_connect/sat2d | ALL |" "| hello_planner/sat2d | ALL |")
    string(FIND "${merged}" "${row}" found)
    if(found EQUAL -1)
      message(FATAL_ERROR "no row '${row}' in the campaign's merged results.md:\n${merged}")
    endif()
  endforeach()
endif()
