# FCL 0.7 (Debian's libfcl-dev): the collision library MoveIt checks with by default.
find_package(fcl REQUIRED)
manip_add_plugin(fcl_collision SOURCES src/fcl_collision.cpp src/fcl_shapes.cpp LIBRARIES fcl)
