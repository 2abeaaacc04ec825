# OMPL 1.5 ships no imported target, and ompl.pc forces -std=c++14: wrap the variables.
find_package(ompl REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
add_library(manip_ompl_dependency INTERFACE)
target_include_directories(manip_ompl_dependency SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(manip_ompl_dependency INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
manip_add_plugin(ompl SOURCES src/ompl_planner.cpp src/plane_carry.cpp LIBRARIES manip_ompl_dependency)
