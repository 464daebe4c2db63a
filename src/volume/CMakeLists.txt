add_library(isomesh_volume
  dense_volume.cpp
  sample_volume.cpp
  array_view.cpp
  voxelizer.cpp
  non_finite.cpp
  histogram.cpp
  resample.cpp
  threshold_suggestions.cpp
  volume_field.cpp
  block_range.cpp
  sparse_volume.cpp
  sparse_voxelizer.cpp
  vdb_archive.cpp
)
target_link_libraries(isomesh_volume PUBLIC isomesh_core isomesh_field PRIVATE TBB::tbb OpenVDB::openvdb isomesh_build_options)
