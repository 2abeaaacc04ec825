manip_add_plugin(image_files SOURCES src/image_files.cpp LIBRARIES manip_vision opencv_imgcodecs)
