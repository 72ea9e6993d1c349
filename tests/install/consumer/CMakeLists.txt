# A project outside csgeval that uses the installed package: find_package(csgeval).
cmake_minimum_required(VERSION 3.20)
project(csgeval_consumer CXX)
find_package(csgeval 0.1 REQUIRED)
add_executable(volume_shared volume.cpp)
target_link_libraries(volume_shared PRIVATE csgeval::csgeval)
add_executable(volume_static volume.cpp)
target_link_libraries(volume_static PRIVATE csgeval::csgeval_static)
