isomesh_add_test(test_io io
  SOURCES nrrd_test.cpp nrrd_vtk_test.cpp volume_reader_test.cpp raw_reader_test.cpp metaimage_reader_test.cpp
          vti_reader_test.cpp vtk_legacy_reader_test.cpp nifti_reader_test.cpp
  LIBS isomesh_io ZLIB::ZLIB VTK::IOImage VTK::IOXML VTK::IOLegacy VTK::CommonDataModel VTK::CommonCore)

# Fuzz target for the NRRD parser (clang's libFuzzer). The reader is compiled
# into the target so that it is instrumented.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_nrrd nrrd_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/io/nrrd_reader.cpp)
  target_compile_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_nrrd PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_nrrd PRIVATE isomesh_volume ZLIB::ZLIB)
endif()
