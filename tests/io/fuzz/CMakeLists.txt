# libFuzzer targets, one executable per parser the project writes itself
# (fuzz_targets.h); built with ISOMESH_BUILD_FUZZERS=ON and clang, together
# with ISOMESH_SANITIZE=address,undefined (scripts/fuzz.sh does both).
set(ISOMESH_FUZZ_TARGETS nrrd nhdr scene_json inr_header inrimage dicom metaimage nifti vti vtk_legacy raw label_names)
add_custom_target(fuzzers)
# The targets' code, compiled once for all of them (isomesh_build_options
# adds the fuzzer's coverage instrumentation); each executable adds only its
# entry point.
add_library(isomesh_fuzz_targets OBJECT fuzz_targets.cpp)
target_link_libraries(isomesh_fuzz_targets PUBLIC isomesh_io isomesh_field isomesh_build_options)
target_include_directories(isomesh_fuzz_targets PRIVATE ${PROJECT_SOURCE_DIR}/src/io)  # dicom_parser.h
foreach(target IN LISTS ISOMESH_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_main.cpp $<TARGET_OBJECTS:isomesh_fuzz_targets>)
  target_compile_definitions(fuzz_${target} PRIVATE ISOMESH_FUZZ_TARGET=${target})
  target_link_libraries(fuzz_${target} PRIVATE isomesh_io isomesh_field isomesh_build_options)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers fuzz_${target})
endforeach()
# The list for scripts/fuzz.sh.
string(REPLACE ";" "\n" _targets "${ISOMESH_FUZZ_TARGETS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt "${_targets}\n")
