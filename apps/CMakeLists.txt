add_subdirectory(manip)
