# Hostile inputs for every registered method (issue 3): samples equal to the
# threshold, constant volumes and extreme thresholds, NaN and Inf, tiny and
# flat volumes, anisotropic spacing, large origins, float precision, random
# fields. Each file states the rule it tests.
isomesh_add_test(test_stability stability
  SOURCES equal_to_iso_test.cpp range_test.cpp non_finite_test.cpp tiny_volume_test.cpp geometry_test.cpp random_fields_test.cpp
    defects_test.cpp
  LIBS isomesh_test_reference isomesh_test_data isomesh_mesher isomesh_volume isomesh_field
  HEAVY "Methods/EqualToIso.RandomIntegerVolumes/*")
