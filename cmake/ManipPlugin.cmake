# manip_add_plugin(<target> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds one plugin as a shared library. The plugin's name and role live only in its
# MANIP_PLUGIN(...) line; the loader finds it by opening the libraries in the plugin folders,
# so nothing here has to repeat them.
function(manip_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET manip::manip)
    target_link_libraries(${target} PRIVATE manip::manip ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE manip ${ARG_LIBRARIES})
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "libmanip_plugin_" OUTPUT_NAME ${target}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED MANIP_BUILD_PLUGIN_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MANIP_BUILD_PLUGIN_DIR})
  endif()
  if(DEFINED MANIP_INSTALL_PLUGIN_SUBDIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${MANIP_INSTALL_PLUGIN_SUBDIR})
  endif()
endfunction()
