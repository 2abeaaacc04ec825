find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
manip_add_plugin(bullet_collision SOURCES src/bullet_collision.cpp LIBRARIES PkgConfig::BULLET)
