# Fault injection (label faults): the output policy under failing writes at
# many byte offsets (a seam in OutputFile), and the isomesh command under a
# file size limit, signals at random moments, concurrent writers and inputs
# truncated while read.
isomesh_add_test(test_faults faults
  SOURCES output_file_test.cpp cli_faults_test.cpp
  LIBS isomesh_io isomesh_mesher isomesh_mesh isomesh_volume isomesh_field OpenMeshCore ZLIB::ZLIB)
target_compile_definitions(test_faults PRIVATE ISOMESH_EXE="$<TARGET_FILE:isomesh>")
add_dependencies(test_faults isomesh)
