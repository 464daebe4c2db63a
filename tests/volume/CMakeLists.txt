isomesh_add_test(test_volume volume
  SOURCES volume_test.cpp histogram_test.cpp resample_test.cpp volume_field_test.cpp block_range_test.cpp
  LIBS isomesh_volume isomesh_field)
