# Numeric IK for any serial chain on orocos-kdl's Levenberg-Marquardt solver. Debian's KDL
# config gives a library name and include folders, not an imported target.
find_package(orocos_kdl REQUIRED)

# The arm model -> KDL chain conversion on its own, so that tests/test_kdl_ik.cpp can check the
# chain against the arm model's forward kinematics.
add_library(kdl_ik_chain STATIC src/kdl_chain.cpp)
if(TARGET manip::manip)
  target_link_libraries(kdl_ik_chain PUBLIC manip::manip ${orocos_kdl_LIBRARIES})
else()
  target_link_libraries(kdl_ik_chain PUBLIC manip ${orocos_kdl_LIBRARIES})
endif()
target_include_directories(kdl_ik_chain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(kdl_ik_chain SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
set_target_properties(kdl_ik_chain PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

manip_add_plugin(kdl_ik SOURCES src/kdl_ik.cpp src/kdl_ik_options.cpp LIBRARIES kdl_ik_chain)
