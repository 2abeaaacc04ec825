find_package(PkgConfig REQUIRED)
# The double-precision build: the single-precision GJK stops within 0.1 mm (GJK_DUPLICATED_EPS),
# which loses a quarter millimetre on a 1 cm cylinder.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
manip_add_plugin(bullet_collision SOURCES src/bullet_collision.cpp LIBRARIES PkgConfig::BULLET manip_bullet_common)
