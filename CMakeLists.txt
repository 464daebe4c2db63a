cmake_minimum_required(VERSION 3.20)
# C is enabled because VTK's CMake config asks for MPI's C component.
project(isomesh VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ISOMESH_BUILD_TESTS "Build the test suite" ON)
option(ISOMESH_BUILD_BENCH "Build the benchmarks" ON)
# The Python module (python/), when pybind11 and numpy are there. Off under
# the sanitizers: an instrumented module cannot load into a plain python3.
option(ISOMESH_BUILD_PYTHON "Build the Python module isomesh" ON)
# Where scripts/fetch_data.sh puts the real scans the tests read (the same
# ISOMESH_DATA_DIR environment variable steers both; set it before the first configure).
if(DEFINED ENV{ISOMESH_DATA_DIR} AND NOT "$ENV{ISOMESH_DATA_DIR}" STREQUAL "")
  set(_isomesh_default_data_dir "$ENV{ISOMESH_DATA_DIR}")
else()
  set(_isomesh_default_data_dir "${PROJECT_SOURCE_DIR}/cache/data")
endif()
set(ISOMESH_DATA_DIR "${_isomesh_default_data_dir}" CACHE PATH "Folder of the fetched test data (scripts/fetch_data.sh)")
# Sanitizers for our own targets, e.g. "address,undefined" (scripts/sanitize.sh).
set(ISOMESH_SANITIZE "" CACHE STRING "-fsanitize= list for isomesh's targets (empty: none)")
# libFuzzer targets (clang only; scripts/fuzz.sh): our targets get coverage
# instrumentation, tests/io/fuzz/ the fuzz_* executables.
option(ISOMESH_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)

# Order matters: VTK before OpenVDB, or the TBB targets clash at configure time.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore IOImage IOXML IOLegacy
  # The label-map peers (peers/vtk_discrete_peer.cpp): vtkDiscreteFlyingEdges3D, vtkDiscreteMarchingCubes.
  FiltersGeneral
  # The viewer only (apps/viewer):
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingVolume RenderingVolumeOpenGL2 InteractionStyle InteractionWidgets)
find_package(Threads REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED COMPONENTS ImageIO)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)
# DICOM's compressed transfer syntaxes (libgdcm-dev; src/io/dicom_decompression.cpp).
find_package(GDCM REQUIRED)
# extract under mpirun (apps/isomesh/distributed_extraction.h), when MPI is
# there (libopenmpi-dev); the build works without it.
find_package(MPI COMPONENTS CXX)
set(ISOMESH_WITH_MPI ${MPI_CXX_FOUND})

# Our libraries are static (a dependency's config turns shared libraries on).
set(BUILD_SHARED_LIBS OFF)

# Options for our own targets only: warnings (the dependencies' headers are
# system headers) and, on x86-64, the v2 baseline (SSE4.2 and POPCNT, every
# x86-64 CPU since 2009): the meshers count crossings with popcount.
add_library(isomesh_build_options INTERFACE)
target_compile_options(isomesh_build_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
set(ISOMESH_ARCH "x86-64-v2" CACHE STRING "-march for our targets on x86-64 (empty: compiler default)")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND ISOMESH_ARCH)
  target_compile_options(isomesh_build_options INTERFACE -march=${ISOMESH_ARCH})
endif()
# On our targets only, not globally: the dependencies' header code (CGAL's
# ImageIO, nlohmann-json, OpenMesh, OpenVDB templates) is compiled inside our
# own files and so is instrumented with them; their prebuilt libraries are
# not, and need not be (ASan and UBSan work across the boundary).
if(ISOMESH_SANITIZE)
  target_compile_options(isomesh_build_options INTERFACE -fsanitize=${ISOMESH_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(isomesh_build_options INTERFACE -fsanitize=${ISOMESH_SANITIZE})
endif()
if(ISOMESH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ISOMESH_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(isomesh_build_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src/core)
add_subdirectory(src/field)
add_subdirectory(src/volume)
add_subdirectory(src/mesh)
add_subdirectory(src/mesher)
add_subdirectory(src/render)
add_subdirectory(src/io)
# The peers (VTK's and OpenVDB's extractors) serve tests, benchmarks and `isomesh bench`.
add_subdirectory(peers)
add_subdirectory(apps/viewer)
add_subdirectory(apps/isomesh)
if(ISOMESH_BUILD_PYTHON AND NOT ISOMESH_SANITIZE AND NOT ISOMESH_BUILD_FUZZERS)
  add_subdirectory(python)
endif()

# Layering: nothing below apps/ links VTK's rendering or interaction modules.
foreach(lib isomesh_core isomesh_field isomesh_volume isomesh_mesh isomesh_mesher isomesh_render isomesh_io)
  get_target_property(deps ${lib} LINK_LIBRARIES)
  foreach(dep IN LISTS deps)
    if(dep MATCHES "VTK::(Rendering|Interaction)")
      message(FATAL_ERROR "${lib} links ${dep}: only apps/viewer may link VTK's rendering modules")
    endif()
  endforeach()
endforeach()

include(cmake/isomesh_install.cmake)

if(ISOMESH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  if(ISOMESH_PYTHON_MODULE)
    add_subdirectory(tests/python)
  endif()
endif()

if(ISOMESH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(ISOMESH_BUILD_FUZZERS)
  add_subdirectory(tests/io/fuzz)
endif()
