add_library(isomesh_core parallel.cpp interrupt_cleanup.cpp patient_frame.cpp)
target_include_directories(isomesh_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(isomesh_core PUBLIC glm::glm TBB::tbb PRIVATE isomesh_build_options)
