add_library(isomesh_io
  nrrd_reader.cpp
  nrrd_writer.cpp
  dicom_parser.cpp
  dicom_reader.cpp
  mesh_writer.cpp
  atomic_output.cpp
  input_source.cpp
)
target_link_libraries(isomesh_io PUBLIC isomesh_core isomesh_field isomesh_volume isomesh_mesh PRIVATE ZLIB::ZLIB OpenMeshCore isomesh_build_options)
