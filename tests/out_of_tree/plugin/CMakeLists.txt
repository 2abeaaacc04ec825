# A complete out-of-tree plugin project: one folder, one source file, one CMake line.
cmake_minimum_required(VERSION 3.22)
project(hello_planner CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(manip REQUIRED)
manip_add_plugin(hello_planner SOURCES hello_planner.cpp)

# Its conformance test: the framework's planner suite (manip/testing/planner_suite.hpp) run
# against hello_planner, found through MANIP_PLUGIN_PATH in this build folder.
find_package(GTest REQUIRED)
enable_testing()
add_executable(hello_planner_conformance hello_planner_conformance.cpp)
target_link_libraries(hello_planner_conformance PRIVATE manip::manip GTest::gtest_main)
target_compile_definitions(hello_planner_conformance PRIVATE
  HELLO_PLANNER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/hello_planner.yaml")
add_dependencies(hello_planner_conformance hello_planner)
add_test(NAME hello_planner_conformance COMMAND hello_planner_conformance)
set_tests_properties(hello_planner_conformance PROPERTIES
  ENVIRONMENT MANIP_PLUGIN_PATH=$<TARGET_FILE_DIR:hello_planner>)
