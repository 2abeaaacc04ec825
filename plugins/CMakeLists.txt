# First-party plugins: one folder each.

# Helpers shared by the plugins built on Bullet.
add_library(manip_bullet_common INTERFACE)
target_include_directories(manip_bullet_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/bullet_common)
add_subdirectory(urdf_arm)
add_subdirectory(planar3_analytic_ik)
add_subdirectory(kdl_ik)
add_subdirectory(sat2d_collision)
add_subdirectory(bullet_collision)
add_subdirectory(fcl_collision)
add_subdirectory(cbracket)
add_subdirectory(rrt_connect)
add_subdirectory(ompl)
add_subdirectory(sim)
add_subdirectory(dynamixel_ax12)
add_subdirectory(sim_camera)
add_subdirectory(v4l2_camera)
add_subdirectory(image_files)
