add_executable(manip_benchmarks micro_benchmarks.cpp)
target_sources(manip_benchmarks PRIVATE spatial_ik_bench.cpp)  # kdl_ik on the six-axis arm
target_link_libraries(manip_benchmarks PRIVATE manip benchmark::benchmark_main)
target_include_directories(manip_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(manip_benchmarks PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(manip_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(manip_bench manip_bench.cpp bench_setup.cpp bench_report.cpp startup.cpp)
add_dependencies(manip_bench manip_cli)  # its start-up line times the manip beside it
target_link_libraries(manip_bench PRIVATE manip manip_apps_common Boost::program_options)
target_include_directories(manip_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# An installed manip-bench finds its default config and scenarios from its own folder.
file(RELATIVE_PATH MANIP_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${MANIP_INSTALL_FULL_DATADIR})
target_compile_definitions(manip_bench PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}" MANIP_DATA_FROM_BINDIR="${MANIP_DATA_FROM_BINDIR}")
set_target_properties(manip_bench PROPERTIES OUTPUT_NAME manip-bench RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS manip_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios DESTINATION ${MANIP_INSTALL_DATADIR}/benchmarks FILES_MATCHING PATTERN "*.yaml")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/bench-campaign.sh DESTINATION ${CMAKE_INSTALL_BINDIR}
  RENAME manip-bench-campaign)

# The board reader on seeded random boards: accuracy, centroid error and time per frame.
add_executable(manip_vision_bench vision_bench.cpp frame_sources.cpp second_source.cpp)
target_link_libraries(manip_vision_bench PRIVATE manip_vision manip_second_renderer
  manip_apps_common opencv_imgcodecs Boost::program_options)
target_compile_definitions(manip_vision_bench PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}" MANIP_DATA_FROM_BINDIR="${MANIP_DATA_FROM_BINDIR}")
set_target_properties(manip_vision_bench PROPERTIES OUTPUT_NAME manip-vision-bench
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS manip_vision_bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The benchmark suite on a family of seeded random planar arms, product against the reference
# planner (tests/reference): scenes solved by each, re-check failures and median time per arm.
if(TARGET manip_reference)
  add_executable(manip_arm_family arm_family_bench.cpp)
  target_link_libraries(manip_arm_family PRIVATE manip manip_reference Boost::program_options)
  target_include_directories(manip_arm_family PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(manip_arm_family PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(manip_arm_family PROPERTIES OUTPUT_NAME manip-arm-family
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
