add_executable(manip_cli main.cpp)
set_target_properties(manip_cli PROPERTIES OUTPUT_NAME manip RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(manip_cli PRIVATE manip manip_apps_common Boost::program_options)
install(TARGETS manip_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
