cmake_minimum_required(VERSION 3.20)
project(crackle VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: this is a solver, and Debug builds are 20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRACKLE_BUILD_TESTS "Build the doctest suite" ON)
option(CRACKLE_NATIVE "Tune for this CPU (-march=native)" OFF)
# One scene across MPI ranks (docs/mpi.md): `mpirun -np N crackle run SCENE`. Off: no MPI at all.
option(CRACKLE_MPI "Build with MPI (Open MPI from Debian: libopenmpi-dev)" OFF)
# The plugins of sdk/examples built in the tree too, from their own CMakeLists.txt, into
# lib/crackle beside the tree's plugins (and not installed): the build tree's crackle then checks
# and runs the examples' committed scenes. On with the tests, which check every committed scene.
option(CRACKLE_BUILD_SDK_EXAMPLES "Build the sdk/examples plugins in the tree (not installed)" ${CRACKLE_BUILD_TESTS})

# The layout of the install tree is also the layout of the build tree, so that
# `crackle` finds its plugins relative to its own location in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CRACKLE_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/crackle)
# The SDK examples' modules, apart from what ships: the build tree's crackle loads them too
# (kExamplePluginFolder, crackle/plugin.hpp), its scene reference leaves them out.
set(CRACKLE_EXAMPLE_PLUGIN_DIR ${PROJECT_BINARY_DIR}/lib/crackle-examples)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

find_package(Boost 1.73 REQUIRED COMPONENTS program_options filesystem)
find_package(yaml-cpp REQUIRED)
# The MPI build takes Debian's parallel HDF5 (libhdf5-openmpi-dev, C and C++), whose wrappers name
# it, so that the ranks of a split run write the fields of each output into one results.h5
# (core/run/parallel_fields.cpp); without it the fields are gathered to rank 0, which writes them.
if(CRACKLE_MPI AND EXISTS /usr/bin/h5pcc.openmpi AND EXISTS /usr/bin/h5c++.openmpi)
  set(HDF5_C_COMPILER_EXECUTABLE /usr/bin/h5pcc.openmpi CACHE FILEPATH "parallel HDF5's C wrapper")
  set(HDF5_CXX_COMPILER_EXECUTABLE /usr/bin/h5c++.openmpi CACHE FILEPATH "parallel HDF5's C++ wrapper")
endif()
find_package(HDF5 REQUIRED COMPONENTS C CXX)
set(CRACKLE_PARALLEL_HDF5 OFF)
if(CRACKLE_MPI AND HDF5_IS_PARALLEL)
  set(CRACKLE_PARALLEL_HDF5 ON)
endif()
if(CRACKLE_MPI)
  message(STATUS "crackle: split runs write results.h5 through parallel HDF5: ${CRACKLE_PARALLEL_HDF5}")
endif()
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
# Google Highway: the vectorised loops, dispatched at run time to the processor's instruction set.
find_package(hwy REQUIRED)
if(CRACKLE_MPI)
  find_package(MPI REQUIRED COMPONENTS C CXX)
endif()
if(CRACKLE_PARALLEL_HDF5)  # parallel HDF5's headers include mpi.h
  set_property(TARGET HDF5::HDF5 APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_C)
endif()
find_package(PkgConfig REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
add_library(crackle_gmsh INTERFACE)
target_include_directories(crackle_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(crackle_gmsh INTERFACE ${GMSH_LIBRARY})

set(CRACKLE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
set(CRACKLE_OPT -O3 -fno-math-errno)
if(CRACKLE_NATIVE)
  list(APPEND CRACKLE_OPT -march=native)
endif()

include(CracklePlugin)
include(CrackleSanitize)

# Before the subfolders, so that the tests an SDK example registers (its law test) are run too.
if(CRACKLE_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(sdk)
if(CRACKLE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
