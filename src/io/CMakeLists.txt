add_library(isomesh_io
  nrrd_reader.cpp
  nrrd_writer.cpp
  mesh_writer.cpp
  atomic_output.cpp
  input_source.cpp
)
target_link_libraries(isomesh_io PUBLIC isomesh_core isomesh_field isomesh_volume isomesh_mesh PRIVATE ZLIB::ZLIB OpenMeshCore isomesh_build_options)

# INRIMAGE through CGAL's ImageIO (header-only here; zlib inside for .inr.gz)
# and OpenVDB files through OpenVDB's own IO.
target_sources(isomesh_io PRIVATE inrimage_header.cpp inrimage_reader.cpp openvdb_reader.cpp)
target_link_libraries(isomesh_io PRIVATE CGAL::CGAL_ImageIO OpenVDB::openvdb)
