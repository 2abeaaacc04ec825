# libmanip_second_renderer: an independent renderer of the Hand/Eye table, written apart from
# the project's own (vision/src/table_renderer.cpp), to judge the board reader with images it
# was not tuned on. Tests and benchmarks link it; nothing shipped does.
add_library(manip_second_renderer STATIC
  src/arm_pose.cpp
  src/camera_effects.cpp
  src/camera_model.cpp
  src/render.cpp
  src/scene_layout.cpp
  src/scene_look.cpp
  src/second_renderer.cpp
  src/shadows.cpp
  src/textures.cpp
  src/truth.cpp)
target_include_directories(manip_second_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(manip_second_renderer PUBLIC manip Eigen3::Eigen opencv_core opencv_imgproc
  opencv_imgcodecs opencv_calib3d)
