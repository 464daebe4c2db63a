isomesh_add_test(test_render render
  SOURCES camera_test.cpp phase_test.cpp transfer_test.cpp volume_marcher_test.cpp
  LIBS isomesh_render)
