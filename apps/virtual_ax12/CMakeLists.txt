# The virtual AX-12 bus: a library for the tests, and a tool to try the Dynamixel config
# without hardware.
add_library(virtual_ax12 STATIC virtual_ax12.cpp)
target_include_directories(virtual_ax12 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(virtual_ax12 PUBLIC manip_ax12_protocol Threads::Threads)
add_executable(virtual_ax12_bus main.cpp)
target_link_libraries(virtual_ax12_bus PRIVATE virtual_ax12)
set_target_properties(virtual_ax12_bus PROPERTIES OUTPUT_NAME virtual-ax12 RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
