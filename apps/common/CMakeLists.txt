find_package(nlohmann_json REQUIRED)
add_library(manip_apps_common STATIC replay.cpp)
target_include_directories(manip_apps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(manip_apps_common PUBLIC manip nlohmann_json::nlohmann_json)
