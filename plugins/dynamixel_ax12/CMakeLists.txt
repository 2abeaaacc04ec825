# The Protocol 1.0 library is also linked by the tests (golden bytes, the virtual bus) and the fuzzer.
add_library(manip_ax12_protocol STATIC src/protocol.cpp)
target_include_directories(manip_ax12_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(manip_ax12_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
manip_add_plugin(dynamixel_ax12 SOURCES src/dynamixel_ax12.cpp src/serial_bus.cpp LIBRARIES manip_ax12_protocol Threads::Threads)

# A libFuzzer target for the status-packet parser, when clang with libFuzzer is on the machine.
find_program(MANIP_CLANGXX NAMES clang++ clang++-14)
if(MANIP_CLANGXX)
  set(fuzzer ${PROJECT_BINARY_DIR}/bin/fuzz_ax12_parser)
  add_custom_command(OUTPUT ${fuzzer}
    COMMAND ${MANIP_CLANGXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined
            -I${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_parser.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/src/protocol.cpp -o ${fuzzer}
    DEPENDS fuzz/fuzz_parser.cpp src/protocol.cpp src/protocol.hpp
    COMMENT "Building the AX-12 status parser fuzzer with clang")
  add_custom_target(fuzz_ax12_parser ALL DEPENDS ${fuzzer})
  set(MANIP_AX12_FUZZER ${fuzzer} PARENT_SCOPE)
endif()
