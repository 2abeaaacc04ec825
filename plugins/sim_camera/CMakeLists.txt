manip_add_plugin(sim_camera SOURCES src/sim_camera.cpp LIBRARIES manip_vision)
