# Installs the framework into a temporary prefix, builds tests/out_of_tree/plugin against it
# with find_package(manip), loads the result through MANIP_PLUGIN_PATH with the installed
# `manip` tool, and runs the project's conformance test: the installed planner suite
# (manip/testing/planner_suite.hpp) against hello_planner, with the installed first-party
# plugins in the other roles.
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
