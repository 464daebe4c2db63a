# CGAL cross-checks shared by the tests. CGAL stays behind cgal_checks.cpp:
# cgal_checks.h includes no CGAL header, so tests that link this library do
# not compile CGAL themselves.
add_library(isomesh_test_cgal STATIC cgal_checks.cpp)
target_include_directories(isomesh_test_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isomesh_test_cgal PUBLIC isomesh_mesh PRIVATE CGAL::CGAL isomesh_build_options)

# Where the fetched real scans are (test_data.h).
add_library(isomesh_test_data INTERFACE)
target_include_directories(isomesh_test_data INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(isomesh_test_data INTERFACE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")
