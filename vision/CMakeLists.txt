# libmanip_vision: the camera model, the table renderer and the board reader, on OpenCV. A
# static library (position-independent) linked into the camera plugins, the game and the tests,
# so that libmanip itself needs no image library.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(nlohmann_json REQUIRED)
add_library(manip_vision STATIC
  src/board_annotate.cpp
  src/board_lines.cpp
  src/board_pieces.cpp
  src/board_reader.cpp
  src/board_squares.cpp
  src/camera_geometry.cpp
  src/random_board.cpp
  src/reading_json.cpp
  src/table_renderer.cpp)
target_include_directories(manip_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(manip_vision PUBLIC manip opencv_core opencv_imgproc opencv_calib3d
  PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(manip_vision PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
add_subdirectory(second_renderer)
