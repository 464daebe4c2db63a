isomesh_add_test(test_render render
  SOURCES camera_test.cpp
  LIBS isomesh_render)
