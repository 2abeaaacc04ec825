add_subdirectory(common)
add_subdirectory(manip)
add_subdirectory(tictactoe)
