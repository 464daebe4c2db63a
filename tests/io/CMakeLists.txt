isomesh_add_test(test_io io
  SOURCES nrrd_test.cpp nrrd_vtk_test.cpp data_cache_test.cpp
  LIBS isomesh_io isomesh_test_data ZLIB::ZLIB VTK::IOImage VTK::CommonDataModel)

# Fuzz target for the NRRD parser (clang's libFuzzer). The reader is compiled
# into the target so that it is instrumented.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_nrrd nrrd_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/io/nrrd_reader.cpp)
  target_compile_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_nrrd PRIVATE isomesh_volume ZLIB::ZLIB)
endif()
