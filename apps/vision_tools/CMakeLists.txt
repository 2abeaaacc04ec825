# `manip-vision`: the command-line tools that read images (OpenCV). `manip read-board` and
# `manip calibrate-camera` run it, so that `manip` itself never maps an image library.
add_executable(manip_vision_tools main.cpp read_board.cpp calibrate_camera.cpp calibrate_board.cpp
  calibrate_chessboard.cpp calibrate_lines.cpp calibrate_output.cpp)
set_target_properties(manip_vision_tools PROPERTIES OUTPUT_NAME manip-vision
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(manip_vision_tools PRIVATE manip manip_vision manip_apps_common
  opencv_imgcodecs opencv_calib3d Boost::program_options)
install(TARGETS manip_vision_tools RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
