isomesh_add_test(test_cli cli
  SOURCES cli_test.cpp chart_test.cpp volume_input_test.cpp scan_input_test.cpp bench_cli_test.cpp compare_test.cpp render_cli_test.cpp render_pictures_test.cpp bad_files_test.cpp sparse_cli_test.cpp
    option_checks_test.cpp progress_cli_test.cpp front_end_test.cpp labels_cli_test.cpp streamed_cli_test.cpp mpi_cli_test.cpp
  LIBS isomesh_io isomesh_test_data isomesh_mesher isomesh_mesh isomesh_volume isomesh_field OpenMeshCore nlohmann_json::nlohmann_json
    VTK::IOImage VTK::IOXML VTK::IOLegacy VTK::CommonDataModel VTK::CommonCore ZLIB::ZLIB OpenVDB::openvdb)
target_compile_definitions(test_cli PRIVATE ISOMESH_EXE="$<TARGET_FILE:isomesh>" ISOMESH_FULL_EXE="$<TARGET_FILE:isomesh-full>")
# OpenMPI's allocations that outlive MPI_Finalize are leaks to LeakSanitizer:
# the mpirun tests (mpi_cli_test.cpp) skip under the sanitizers.
if(ISOMESH_SANITIZE)
  target_compile_definitions(test_cli PRIVATE ISOMESH_UNDER_SANITIZERS)
endif()
add_dependencies(test_cli isomesh isomesh-full)
