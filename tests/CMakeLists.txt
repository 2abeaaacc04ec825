include(GoogleTest)
find_package(nlohmann_json REQUIRED)

# Test plugins go to their own folder, found through MANIP_PLUGIN_PATH, so that the real
# plugin folder lists only real plugins.
set(MANIP_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test_plugins)
foreach(kind ARM IK WORLD PLANNER OLD_API NOT_A_PLUGIN BEFORE_MANIFESTS)
  string(TOLOWER ${kind} lower)
  add_library(test_${lower} MODULE plugins/test_plugins.cpp)
  target_link_libraries(test_${lower} PRIVATE manip)
  target_compile_definitions(test_${lower} PRIVATE TEST_PLUGIN_${kind})
  set_target_properties(test_${lower} PROPERTIES PREFIX "libmanip_plugin_"
    LIBRARY_OUTPUT_DIRECTORY ${MANIP_TEST_PLUGIN_DIR} CXX_VISIBILITY_PRESET hidden)
  list(APPEND MANIP_TEST_PLUGINS test_${lower})
endforeach()


# What every test shares, built once: the command runner, and a precompiled header of
# GoogleTest, GoogleMock, Eigen and the standard library (the bulk of each test's compile).
add_library(manip_test_support STATIC support/run_command.cpp)
target_include_directories(manip_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(manip_test_support PUBLIC MANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MANIP_BINARY_DIR="${PROJECT_BINARY_DIR}")
# The sanitizer tree (MANIP_SANITIZE with gcc, or MANIP_FUZZ with clang, as CI builds it) runs
# the tests that exercise memory. It leaves out the whole-program runs that only repeat the
# plain build's: an install and an out-of-tree build, tic-tac-toe sessions on the command line,
# the browser viewer and the arm family (whose time limits would decide what it compares).
if(MANIP_SANITIZE OR MANIP_FUZZ)
  set(MANIP_SANITIZED ON)
endif()
# The tests themselves build at -O1, in half the time: the code they exercise is the
# framework's and the plugins', optimised as users get it. Instrumented for the sanitizers,
# at -O0, which halves their build again (they were half of that tree's build time).
if(MANIP_SANITIZED)
  set(MANIP_TEST_OPTIMISATION -O0)
else()
  set(MANIP_TEST_OPTIMISATION -O1)
endif()
target_compile_options(manip_test_support PUBLIC
  $<$<CONFIG:Release,RelWithDebInfo>:${MANIP_TEST_OPTIMISATION}>)
target_link_libraries(manip_test_support PUBLIC manip GTest::gtest_main GTest::gmock)
add_executable(manip_test_pch support/pch_anchor.cpp)
target_link_libraries(manip_test_pch PRIVATE manip_test_support)
target_precompile_headers(manip_test_pch PRIVATE support/test_pch.hpp)

# manip_add_test(<name> SOURCES ... [LIBRARIES ...] [COST seconds])
# COST, about how long the executable's longest tests take, lets ctest start them first in a
# fresh tree, which has no timings of its own yet, instead of leaving them for the end.
function(manip_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE manip_test_support ${ARG_LIBRARIES})
  target_precompile_headers(${name} REUSE_FROM manip_test_pch)
  add_dependencies(${name} ${MANIP_TEST_PLUGINS})
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "MANIP_PLUGIN_PATH=${MANIP_TEST_PLUGIN_DIR}"
    COST ${ARG_COST} DISCOVERY_TIMEOUT 60)
endfunction()

manip_add_test(test_plugin_loader SOURCES test_plugin_loader.cpp)
manip_add_test(test_reach SOURCES test_reach.cpp)
manip_add_test(test_hostile_input SOURCES test_hostile_input.cpp)
manip_add_test(test_config SOURCES test_config.cpp)
manip_add_test(test_parameter_ranges SOURCES test_parameter_ranges.cpp)
manip_add_test(test_cli SOURCES test_cli.cpp)
add_dependencies(test_cli manip_cli)


# Installs into a temporary prefix and builds an out-of-tree plugin with find_package(manip).
if(NOT MANIP_SANITIZED)
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/out_of_tree -DWITH_BENCH=${MANIP_BUILD_BENCHMARKS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree/run.cmake)
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 600 COST 45)
endif()
manip_add_test(test_urdf_arm SOURCES test_urdf_arm.cpp)
manip_add_test(test_planar3_ik SOURCES test_planar3_ik.cpp)
manip_add_test(test_kdl_ik SOURCES test_kdl_ik.cpp test_planar3_pose.cpp LIBRARIES kdl_ik_chain)
manip_add_test(test_collision SOURCES test_collision.cpp)
manip_add_test(test_collision_crosscheck SOURCES test_collision_crosscheck.cpp)
manip_add_test(test_fcl_collision SOURCES test_fcl_collision.cpp)
manip_add_test(test_fcl_crosscheck SOURCES test_fcl_crosscheck.cpp COST 20)
manip_add_test(test_cbracket SOURCES test_cbracket.cpp)
manip_add_test(test_pivot SOURCES test_pivot.cpp)
manip_add_test(test_push_rule SOURCES test_push_rule.cpp)
manip_add_test(test_planners SOURCES test_planners.cpp)
# The role conformance kit (framework/include/manip/testing/) on the first-party plugins.
manip_add_test(test_conformance SOURCES test_conformance.cpp)
manip_add_test(test_conformance_pose_ik SOURCES test_conformance_pose_ik.cpp)
# Replacing the global operator new does not mix with the sanitizers' allocator: this test
# runs in the plain build only.
if(NOT MANIP_SANITIZED)
  manip_add_test(test_planner_allocations SOURCES test_planner_allocations.cpp)
endif()
manip_add_test(test_grasper SOURCES test_grasper.cpp)
manip_add_test(test_relocation SOURCES test_relocation.cpp COST 70)
manip_add_test(test_deliveries SOURCES test_deliveries.cpp)
manip_add_test(test_grasper_errors SOURCES test_grasper_errors.cpp)
manip_add_test(test_scene SOURCES test_scene.cpp COST 30)
manip_add_test(test_spatial_requests SOURCES test_spatial_requests.cpp COST 20)
manip_add_test(test_docs SOURCES test_docs.cpp)
manip_add_test(test_readme_snippet SOURCES test_readme_snippet.cpp)
manip_add_test(test_tictactoe SOURCES test_tictactoe.cpp LIBRARIES tictactoe_core COST 90)
if(NOT MANIP_SANITIZED)
manip_add_test(test_tictactoe_cli SOURCES test_tictactoe_cli.cpp LIBRARIES tictactoe_core COST 20)
add_dependencies(test_tictactoe_cli tictactoe manip_cli manip_vision_tools)
add_test(NAME tictactoe_cli_game COMMAND tictactoe --config ${PROJECT_SOURCE_DIR}/config/handeye_sim.yaml --games 2 --seed 1 --json)
set_tests_properties(tictactoe_cli_game PROPERTIES PASS_REGULAR_EXPRESSION "\"completed\": 2")
# The default config has a camera: the games above read the board from it; these two read it
# from the simulator's poses, and a laid-out game from the camera.
add_test(NAME tictactoe_cli_game_world COMMAND tictactoe --config ${PROJECT_SOURCE_DIR}/config/handeye_sim.yaml --games 1 --seed 1 --board world --json)
set_tests_properties(tictactoe_cli_game_world PROPERTIES PASS_REGULAR_EXPRESSION "\"board_from\": \"world\"[^}]*\"completed\": 1|\"completed\": 1[^}]*\"board_from\": \"world\"")
endif()
# The board reader on rendered frames, and the camera plugins.
manip_add_test(test_vision SOURCES test_vision.cpp LIBRARIES manip_vision opencv_imgcodecs)
manip_add_test(test_read_board SOURCES test_read_board.cpp LIBRARIES manip_vision opencv_imgcodecs
  manip_second_renderer nlohmann_json::nlohmann_json COST 10)
add_dependencies(test_read_board manip_cli manip_vision_tools)
manip_add_test(test_vision_unseen SOURCES test_vision_unseen.cpp LIBRARIES manip_vision
  opencv_imgcodecs)
manip_add_test(test_cameras SOURCES test_cameras.cpp LIBRARIES manip_vision)
# The second, independent renderer the board reader is judged with (vision/second_renderer/):
# a judge, not the product, and a hundred seconds of ray casting under the sanitizers, so in
# the plain build only.
if(NOT MANIP_SANITIZED)
  manip_add_test(test_second_renderer SOURCES test_second_renderer.cpp
    LIBRARIES manip_second_renderer COST 15)
endif()
# `manip calibrate-camera` on images made through a known camera (OpenCV draws and projects
# them; manip_vision brings its include path and core, imgproc and calib3d).
manip_add_test(test_calibrate_camera SOURCES test_calibrate_camera.cpp
  LIBRARIES manip_vision opencv_imgcodecs)
add_dependencies(test_calibrate_camera manip_vision_tools)
if(NOT MANIP_SANITIZED)
  manip_add_test(test_viewer SOURCES test_viewer.cpp)
  add_dependencies(test_viewer tictactoe)
  manip_add_test(test_viewer_3d SOURCES test_viewer_3d.cpp)
  add_dependencies(test_viewer_3d manip_cli)
endif()
if(MANIP_BUILD_BENCHMARKS)
  # The comparison harness: its outputs, its refusals, and campaigns sharded with
  # scripts/bench-campaign.sh (GNU parallel, Slurm) against one unsharded run.
  foreach(test harness errors campaign)
    add_test(NAME bench_${test} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_${test}_test.sh
      $<TARGET_FILE:manip_bench> ${PROJECT_SOURCE_DIR})
  endforeach()
endif()
manip_add_test(test_dynamixel SOURCES test_dynamixel.cpp LIBRARIES virtual_ax12)
add_dependencies(test_dynamixel tictactoe manip_cli)
manip_add_test(test_actuator_faults SOURCES test_actuator_faults.cpp LIBRARIES virtual_ax12)
add_dependencies(test_actuator_faults tictactoe manip_cli virtual_ax12_bus)
manip_add_test(test_ax12_timing SOURCES test_ax12_timing.cpp LIBRARIES virtual_ax12)
add_dependencies(test_ax12_timing manip_cli)
if(MANIP_AX12_FUZZER)
  add_test(NAME ax12_parser_fuzz COMMAND ${MANIP_AX12_FUZZER} -max_total_time=10 -seed=1)
endif()

add_subdirectory(fuzz)

# Hostile input to the programs (tests/faults/cases.txt): each case's exit status and message.
add_test(NAME fault_campaign
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/fault-campaign.sh ${PROJECT_BINARY_DIR})

# The reference planner (tests/reference/): an independent judge of which move_to scenes can be
# solved, sharing no code with the product's planners; linked by the tests that compare them.
add_library(manip_reference STATIC reference/reference_planner.cpp
  reference/carry_search.cpp reference/reference_kinematics.cpp reference/free_rrt.cpp)
target_include_directories(manip_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference)
target_link_libraries(manip_reference PUBLIC manip)
manip_add_test(test_reference_planner SOURCES test_reference_planner.cpp LIBRARIES manip_reference)
# A few arms of the random family against the reference planner (the whole family:
# manip-arm-family in benchmarks/).
if(NOT MANIP_SANITIZED)
  manip_add_test(test_arm_family SOURCES test_arm_family.cpp LIBRARIES manip_reference COST 60)
endif()
