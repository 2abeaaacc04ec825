# A complete out-of-tree plugin project: one folder, one source file, one CMake line.
cmake_minimum_required(VERSION 3.22)
project(hello_planner CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(manip REQUIRED)
manip_add_plugin(hello_planner SOURCES hello_planner.cpp)
