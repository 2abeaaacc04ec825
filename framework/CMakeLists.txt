add_library(manip SHARED
  src/check/push_rule.cpp
  src/config.cpp
  src/grasper.cpp
  src/grasper_holds.cpp
  src/grasper_move.cpp
  src/grasper_session.cpp
  src/motion_validator.cpp
  src/object_table.cpp
  src/plugin_loader.cpp
  src/plugin_params.cpp
  src/robot.cpp
  src/scene.cpp
  src/trajectory_timing.cpp
  src/types.cpp)
add_library(manip::manip ALIAS manip)
target_include_directories(manip PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(manip PUBLIC Eigen3::Eigen yaml-cpp PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(manip PRIVATE
  MANIP_BUILD_PLUGIN_DIR="${MANIP_BUILD_PLUGIN_DIR}"
  MANIP_BUILD_LIB_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_target_properties(manip PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
install(TARGETS manip EXPORT manipTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/manip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
