# ITK's geodesic active contour, the peer of bench_level_set: a project of its own, so that ITK is
# no dependency of the package's build. scripts/bench_level_set.sh configures it into
# build/bench/itk_peer when ITK is installed (Debian: libinsighttoolkit5-dev).
cmake_minimum_required(VERSION 3.16)
project(ds_itk_peer LANGUAGES C CXX) # (C: the find modules of ITK's dependencies, HDF5, need it)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ITK REQUIRED COMPONENTS ITKCommon ITKLevelSets ITKImageGradient)
include(${ITK_USE_FILE})

add_executable(itk_gac itk_gac.cpp)
target_link_libraries(itk_gac PRIVATE ${ITK_LIBRARIES})
