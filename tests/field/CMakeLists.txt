isomesh_add_test(test_field field
  SOURCES
    shapes_test.cpp
    noise_test.cpp
    bias_gain_test.cpp
    hypertexture_test.cpp
    csg_test.cpp
    transform_test.cpp
    surface_distance_test.cpp
    gradient_test.cpp
    scene_test.cpp
    lipschitz_test.cpp
    scene_nesting_test.cpp
  LIBS isomesh_field)
target_compile_definitions(test_field PRIVATE ISOMESH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
