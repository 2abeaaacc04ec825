# First-party plugins: one folder each.
add_subdirectory(urdf_arm)
add_subdirectory(planar3_analytic_ik)
