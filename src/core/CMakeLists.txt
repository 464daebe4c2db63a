add_library(isomesh_core parallel.cpp interrupt_cleanup.cpp patient_frame.cpp)
# The version header is made in the build folder (cmake/version.h.in).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/isomesh/version.h @ONLY)
target_include_directories(isomesh_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(isomesh_core PUBLIC glm::glm TBB::tbb PRIVATE isomesh_build_options)
