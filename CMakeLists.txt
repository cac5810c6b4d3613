cmake_minimum_required(VERSION 3.16)
project(DeformableSurface VERSION 0.1.0 LANGUAGES CXX)

# Deformable models over CGAL's FaceGraph: a header-only INTERFACE library plus its examples,
# tests, benchmarks and documentation.

option(DS_BUILD_EXAMPLES "Build the examples into bin/" ON)
option(DS_BUILD_TESTS "Build the Catch2 test suite (ctest)" ON)
option(DS_BUILD_BENCHMARKS "Build the benchmarks into bin/" OFF)
option(DS_BUILD_DOC "Add a 'doc' target that runs doxygen (warnings are errors)" ON)
option(DS_SANITIZE "Build at -O1 under AddressSanitizer and UndefinedBehaviorSanitizer (any error aborts)" OFF)
option(DS_FUZZ "Build the libFuzzer targets only (clang; see scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# CGAL warns when it is compiled in Release without this; we want Release everywhere.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

if(DS_SANITIZE)
  # after the build type's -O3, so that -O1 wins. The undefined behaviour checks stop the program
  # through UBSAN_OPTIONS=halt_on_error=1 (scripts/test.sh), which leaves them recoverable so that a
  # suppression file can name the dependencies' own. Lean on purpose, so that the second build stays
  # near the cost of the first (measured on one test, two cores: 1.2 times its Release compile, where
  # the full set with line tables takes 3.7 times): no debug info (the reports name functions
  # through the symbol table), no use-after-scope instrumentation, and no vptr, null or alignment
  # checks (CGAL's and Boost's templates make them the costliest; a null dereference still stops
  # AddressSanitizer with a report).
  add_compile_options(-O1 -g0 -fno-omit-frame-pointer -fsanitize=address,undefined
                      -fno-sanitize=vptr,null,alignment -fno-sanitize-address-use-after-scope)
  add_link_options(-fsanitize=address,undefined)
endif()

find_program(DS_CCACHE ccache)
if(DS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DS_CCACHE})
endif()

find_package(CGAL 5.5 REQUIRED COMPONENTS ImageIO)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "DeformableSurface needs Eigen 3 (Debian: libeigen3-dev)")
endif()
if(NOT TARGET CGAL::TBB_support)
  message(FATAL_ERROR "DeformableSurface needs TBB (Debian: libtbb-dev)")
endif()

# --- the library ----------------------------------------------------------------------------
add_library(DeformableSurface INTERFACE)
add_library(DeformableSurface::DeformableSurface ALIAS DeformableSurface)
target_include_directories(DeformableSurface INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(DeformableSurface INTERFACE cxx_std_17)
target_link_libraries(DeformableSurface INTERFACE
  CGAL::CGAL CGAL::CGAL_ImageIO CGAL::Eigen3_support CGAL::TBB_support)

# Warnings for the package's own code only: CGAL, Eigen, Boost and TBB come in as system
# includes (imported targets), so -Wall -Wextra speaks about our sources.
add_library(ds_warnings INTERFACE)
target_compile_options(ds_warnings INTERFACE -Wall -Wextra)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# An example or benchmark: one source file, linked to the package, into bin/.
function(ds_add_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE DeformableSurface::DeformableSurface ds_warnings)
  target_compile_definitions(${name} PRIVATE DS_DATA_DIR="${DS_DATA_DIR}")
endfunction()

# Where the examples, tests and benchmarks find CGAL's sample data by default.
set(DS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data" CACHE PATH "CGAL sample data (extracted by scripts/setup.sh)")

if(DS_FUZZ)
  # the fuzz targets alone, into fuzz/
  add_subdirectory(test/DeformableSurface/fuzz)
  return()
endif()
if(DS_BUILD_EXAMPLES)
  add_subdirectory(examples/DeformableSurface)
endif()
if(DS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/DeformableSurface)
endif()
if(DS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/DeformableSurface)
endif()
if(DS_BUILD_DOC)
  add_subdirectory(doc/DeformableSurface)
endif()

# --- install and export ---------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/DeformableSurface)
install(TARGETS DeformableSurface EXPORT DeformableSurfaceTargets)
install(DIRECTORY include/DeformableSurface DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT DeformableSurfaceTargets NAMESPACE DeformableSurface:: DESTINATION ${DS_CMAKE_DIR})
configure_package_config_file(cmake/DeformableSurfaceConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/DeformableSurfaceConfig.cmake INSTALL_DESTINATION ${DS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/DeformableSurfaceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/DeformableSurfaceConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/DeformableSurfaceConfigVersion.cmake
        DESTINATION ${DS_CMAKE_DIR})
