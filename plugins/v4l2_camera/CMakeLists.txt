manip_add_plugin(v4l2_camera SOURCES src/v4l2_camera.cpp LIBRARIES manip_vision opencv_videoio)
