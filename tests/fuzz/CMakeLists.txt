# The loaders' fuzz targets. With MANIP_FUZZ (clang, scripts/fuzz.sh) they are libFuzzer
# programs; in every other build each is a plain program. Either way each replays its seed
# corpus and the regression inputs once, as a test (and so under the sanitizer pass too).
set(MANIP_FUZZ_TARGETS scene config urdf)
foreach(target ${MANIP_FUZZ_TARGETS})
  if(MANIP_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE manip)
  target_compile_definitions(fuzz_${target} PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()

if(MANIP_BUILD_TESTS)
  # libFuzzer runs the inputs of the folders it is given and stops with -runs=0.
  set(replay_only $<$<BOOL:${MANIP_FUZZ}>:-runs=0>)
  set(seeds_scene ${PROJECT_SOURCE_DIR}/config/scenes ${PROJECT_SOURCE_DIR}/benchmarks/scenarios)
  set(seeds_config ${PROJECT_SOURCE_DIR}/config ${PROJECT_SOURCE_DIR}/tests/config)
  set(seeds_urdf ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/tests/robots)
  foreach(target ${MANIP_FUZZ_TARGETS})
    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_${target} ${replay_only} ${seeds_${target}} ${regressions})
    set_tests_properties(fuzz_replay_${target} PROPERTIES
      ENVIRONMENT "MANIP_PLUGIN_PATH=${MANIP_BUILD_PLUGIN_DIR}")
  endforeach()
endif()
