manip_add_plugin(sat2d_collision SOURCES src/sat2d_collision.cpp)
