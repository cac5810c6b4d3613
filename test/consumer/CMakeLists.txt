# A user's project: finds the installed DeformableSurface and links its target.
cmake_minimum_required(VERSION 3.16)
project(DeformableSurfaceConsumer LANGUAGES CXX)
find_package(DeformableSurface 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE DeformableSurface::DeformableSurface)
