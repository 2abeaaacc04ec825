add_library(manip SHARED
  src/check/path_recheck.cpp
  src/check/push_rule.cpp
  src/collision/object_table.cpp
  src/config/camera_calibration.cpp
  src/config/config.cpp
  src/config/robot.cpp
  src/config/yaml_reader.cpp
  src/core/interfaces.cpp
  src/core/planar_chain.cpp
  src/core/types.cpp
  src/grasper/execution.cpp
  src/grasper/goals.cpp
  src/grasper/grasper.cpp
  src/grasper/grasper_options.cpp
  src/grasper/holds.cpp
  src/grasper/nudges.cpp
  src/grasper/phases.cpp
  src/grasper/reach.cpp
  src/grasper/relocation.cpp
  src/grasper/staging.cpp
  src/grasper/request_checks.cpp
  src/grasper/revalidate.cpp
  src/grasper/sequences.cpp
  src/grasper/trajectory_timing.cpp
  src/motion/motion_validator.cpp
  src/plugins/plugin_file.cpp
  src/plugins/plugin_loader.cpp
  src/plugins/plugin_params.cpp
  src/scene/scene.cpp)
add_library(manip::manip ALIAS manip)
target_include_directories(manip PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manip PUBLIC Eigen3::Eigen yaml-cpp PRIVATE PkgConfig::libelf ${CMAKE_DL_LIBS})
# Private headers are named from src/, by the stage they belong to ("config/yaml_reader.hpp").
target_include_directories(manip PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_precompile_headers(manip PRIVATE src/framework_pch.hpp)
target_compile_definitions(manip PRIVATE
  MANIP_BUILD_PLUGIN_DIR="${MANIP_BUILD_PLUGIN_DIR}"
  MANIP_BUILD_LIB_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(MANIP_SANITIZE)
  # A sanitized libmanip needs the sanitizer runtimes linked into every program that uses it,
  # out-of-tree ones included (the exported target carries this).
  target_link_options(manip INTERFACE -fsanitize=address,undefined)
endif()
set_target_properties(manip PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
install(TARGETS manip EXPORT manipTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/manip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
