manip_add_plugin(rrt_connect SOURCES src/rrt_connect.cpp src/plane_lattice.cpp src/plane_moves.cpp
  src/smoothing.cpp)
