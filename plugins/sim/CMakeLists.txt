find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
manip_add_plugin(sim SOURCES src/sim_actuator.cpp LIBRARIES PkgConfig::BULLET64 manip_bullet_common)
