# The camera plugin reads and checks its parameters without OpenCV; vision's renderer, on
# OpenCV, is a module of its own in sim_camera/ beside the plugin (not a plugin itself: the
# loader does not look into sub-folders), loaded at the first frame (src/frames.hpp).
manip_add_plugin(sim_camera SOURCES src/sim_camera.cpp)
target_include_directories(sim_camera PRIVATE ${PROJECT_SOURCE_DIR}/vision/include)

add_library(manip_sim_camera_frames MODULE src/frames.cpp)
target_link_libraries(manip_sim_camera_frames PRIVATE manip manip_vision)
set_target_properties(manip_sim_camera_frames PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${MANIP_BUILD_PLUGIN_DIR}/sim_camera)
install(TARGETS manip_sim_camera_frames LIBRARY DESTINATION ${MANIP_INSTALL_PLUGIN_SUBDIR}/sim_camera)
# A frame needs the module: whatever builds the plugin builds it too.
add_dependencies(sim_camera manip_sim_camera_frames)
