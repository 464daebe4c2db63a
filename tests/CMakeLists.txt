# One test binary per layer, labelled by layer (ctest -L mesher). HEAVY is a
# gtest filter of tests labelled <layer>-heavy instead (one label: discovered
# tests cannot carry a list; -L io and -L heavy both match it): slow under
# the sanitizers, where scripts/sanitize.sh runs them on a bounded subset of
# their cases (ISOMESH_HEAVY_STRIDE; see tests/support/heavy_tests.h).
function(isomesh_add_test name label)
  cmake_parse_arguments(ARG "" "HEAVY" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main isomesh_build_options)
  if(ARG_HEAVY)
    gtest_discover_tests(${name} TEST_FILTER "-${ARG_HEAVY}" PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${name} TEST_FILTER "${ARG_HEAVY}" PROPERTIES LABELS ${label}-heavy DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(field)
add_subdirectory(volume)
add_subdirectory(sparse)
add_subdirectory(mesh)
add_subdirectory(mesher)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(faults)
add_subdirectory(stability)
add_subdirectory(topology)
add_subdirectory(render)
add_subdirectory(viewer)
add_subdirectory(install)

# The docs' figures that do not depend on the machine, against fresh runs of
# the command (scripts/doc_figures.py; docs/checked_figures.tsv lists them).
find_program(ISOMESH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ISOMESH_SYSTEM_PYTHON)
  add_test(NAME docs.figures COMMAND ${ISOMESH_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/doc_figures.py --build ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.figures PROPERTIES LABELS docs)
endif()
