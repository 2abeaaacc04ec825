add_subdirectory(common)
add_subdirectory(manip)
add_subdirectory(tictactoe)
add_subdirectory(virtual_ax12)
