isomesh_add_test(test_io io
  # Each damaged VDB file costs a fork and, under ASan, gigabyte allocations.
  HEAVY "OpenVdb.DamagedFilesOnlyEverThrowInputError"
  SOURCES nrrd_test.cpp nrrd_vtk_test.cpp
  LIBS isomesh_io ZLIB::ZLIB VTK::IOImage VTK::CommonDataModel)

# INRIMAGE (CGAL's ImageIO) and OpenVDB readers; the real CT test meshes the
# scan and compares with VTK's flying edges (tests/mesher/vtk_agreement.h).
target_sources(test_io PRIVATE inrimage_test.cpp openvdb_test.cpp)
target_include_directories(test_io PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesher)
target_link_libraries(test_io PRIVATE isomesh_mesher isomesh_peers isomesh_test_cgal CGAL::CGAL_ImageIO OpenVDB::openvdb)
# Until tests/support/test_data.h lands: the data cache's default folder.
target_compile_definitions(test_io PRIVATE ISOMESH_CACHE_DATA_DIR="${PROJECT_SOURCE_DIR}/cache/data")

# Inputs kept for the fuzz targets (tests/io/fuzz/), replayed here: seeds must
# parse, inputs that once crashed must return or throw InputError.
target_sources(test_io PRIVATE fuzz_regression_test.cpp fuzz/fuzz_targets.cpp)
target_link_libraries(test_io PRIVATE isomesh_field)
target_compile_definitions(test_io PRIVATE ISOMESH_FUZZ_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
