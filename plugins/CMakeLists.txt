# First-party plugins: one folder each.
add_subdirectory(urdf_arm)
add_subdirectory(planar3_analytic_ik)
add_subdirectory(sat2d_collision)
add_subdirectory(bullet_collision)
add_subdirectory(cbracket)
add_subdirectory(rrt_connect)
add_subdirectory(ompl)
add_subdirectory(sim)
