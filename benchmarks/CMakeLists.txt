add_executable(manip_benchmarks micro_benchmarks.cpp)
target_link_libraries(manip_benchmarks PRIVATE manip benchmark::benchmark_main)
target_include_directories(manip_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(manip_benchmarks PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(manip_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(manip_bench manip_bench.cpp bench_report.cpp)
target_link_libraries(manip_bench PRIVATE manip manip_apps_common Boost::program_options)
target_include_directories(manip_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(manip_bench PRIVATE MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(manip_bench PROPERTIES OUTPUT_NAME manip-bench RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
