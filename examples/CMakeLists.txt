# Examples of the C++ library: each a program of its own, built against the
# installed package as any other project would (find_package(isomesh)).
# The test install.package (tests/install/install_test.cmake) builds them
# against a fresh install and checks what they print against the isomesh
# command on the same input, so that they cannot rot. docs/library.md
# walks through them.
cmake_minimum_required(VERSION 3.20)
project(isomesh_examples LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(isomesh 0.1 REQUIRED)
foreach(example scan_to_mesh segmentation_to_surfaces procedural_density)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE isomesh::isomesh)
endforeach()
