# A project outside plaster that uses an installed plaster through find_package (the README's example).
cmake_minimum_required(VERSION 3.20)
project(plaster_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(plaster 0.1 REQUIRED)
add_executable(mesh_example mesh_example.cpp)
target_link_libraries(mesh_example PRIVATE plaster::mesher plaster::io)
