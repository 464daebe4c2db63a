isomesh_add_test(test_io io
  SOURCES nrrd_test.cpp nrrd_vtk_test.cpp
  LIBS isomesh_io ZLIB::ZLIB VTK::IOImage VTK::CommonDataModel)

# Fuzz target for the NRRD parser (clang's libFuzzer). The reader is compiled
# into the target so that it is instrumented.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_nrrd nrrd_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/io/nrrd_reader.cpp)
  target_compile_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_nrrd PRIVATE isomesh_volume ZLIB::ZLIB)
endif()

# INRIMAGE (CGAL's ImageIO) and OpenVDB readers; the real CT test meshes the
# scan and compares with VTK's flying edges (tests/mesher/vtk_agreement.h).
target_sources(test_io PRIVATE inrimage_test.cpp openvdb_test.cpp)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesher)
target_link_libraries(test_io PRIVATE isomesh_mesher isomesh_peers isomesh_test_cgal CGAL::CGAL_ImageIO OpenVDB::openvdb)
# Until tests/support/test_data.h lands: the data cache's default folder.
target_compile_definitions(test_io PRIVATE ISOMESH_CACHE_DATA_DIR="${PROJECT_SOURCE_DIR}/cache/data")
