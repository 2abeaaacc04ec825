manip_add_plugin(cbracket SOURCES src/cbracket.cpp)
