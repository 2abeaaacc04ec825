manip_add_plugin(rrt_connect SOURCES src/rrt_connect.cpp)
