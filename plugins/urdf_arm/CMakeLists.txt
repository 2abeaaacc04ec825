find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(console_bridge REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
manip_add_plugin(urdf_arm SOURCES src/urdf_arm.cpp src/urdf_source.cpp src/urdf_checks.cpp
  LIBRARIES urdfdom::urdfdom_model assimp::assimp console_bridge::console_bridge ${TINYXML_LIBRARY})
