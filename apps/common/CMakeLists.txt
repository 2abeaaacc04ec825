find_package(nlohmann_json REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
add_library(manip_apps_common STATIC cli.cpp replay.cpp)
target_include_directories(manip_apps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(manip_apps_common PUBLIC manip nlohmann_json::nlohmann_json
  Boost::program_options)
# The precompiled header of the programs' libraries (tictactoe_core reuses it; the programs
# themselves are one file each).
target_precompile_headers(manip_apps_common PRIVATE apps_pch.hpp)
