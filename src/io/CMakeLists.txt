add_library(isomesh_io
  nrrd_reader.cpp
  world_frame.cpp
  nrrd_writer.cpp
  dicom_parser.cpp
  dicom_frames.cpp
  dicom_deflate.cpp
  dicom_reader.cpp
  mesh_writer.cpp
  streamed_mesh_writer.cpp
  slab_reader.cpp
  output_file.cpp
  library_messages.cpp
  mesh_encoders.cpp
  vtp_encoder.cpp
  input_source.cpp
  volume_reader.cpp
  volume_file.cpp
  vtk_reading.cpp
  vtk_image_geometry.cpp
  header_checks.cpp
  raw_reader.cpp
  sample_decoding.cpp
  metaimage_reader.cpp
  metaimage_header.cpp
  vti_reader.cpp
  vtk_legacy_reader.cpp
  nifti_reader.cpp
  nifti_vtk_decoding.cpp
  library_formats.cpp
  image_writer.cpp
  vtk_polydata.cpp
  label_names.cpp
)
target_link_libraries(isomesh_io PUBLIC isomesh_core isomesh_field isomesh_volume isomesh_mesh isomesh_render
  PRIVATE ZLIB::ZLIB OpenMeshCore VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage
  VTK::IOXML VTK::IOLegacy isomesh_build_options)

# INRIMAGE through CGAL's ImageIO (header-only here; zlib inside for .inr.gz)
# and OpenVDB files through OpenVDB's own IO.
target_sources(isomesh_io PRIVATE inrimage_header.cpp inrimage_reader.cpp openvdb_reader.cpp openvdb_writer.cpp reading_child.cpp)
target_link_libraries(isomesh_io PRIVATE CGAL::CGAL_ImageIO OpenVDB::openvdb)

# Compressed DICOM pixel data through GDCM's codecs (dicom_decompression.h).
target_sources(isomesh_io PRIVATE dicom_decompression.cpp)
target_link_libraries(isomesh_io PRIVATE gdcmMSFF)

# Stand-ins for the code above that calls VTK or OpenVDB
# (isomesh/io/without_libraries.h), for the front end isomesh.
add_library(isomesh_io_without_libraries OBJECT without_libraries.cpp)
target_link_libraries(isomesh_io_without_libraries PRIVATE isomesh_core isomesh_field isomesh_volume isomesh_mesh isomesh_build_options)
