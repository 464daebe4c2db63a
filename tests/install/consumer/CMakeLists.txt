# A project of someone else's that uses the installed isomesh package
# (tests/install/install_test.cmake configures it against a fresh prefix).
cmake_minimum_required(VERSION 3.20)
project(isomesh_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(isomesh 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE isomesh::isomesh)
# One layer alone is enough for a mesher-only user.
add_executable(consumer_mesher main.cpp)
target_link_libraries(consumer_mesher PRIVATE isomesh::mesher isomesh::field)
target_compile_definitions(consumer_mesher PRIVATE MESHER_ONLY)
