# The install tree and the .deb, checked as a user meets them (label
# `install`): not under the sanitizers or the fuzzers, whose libraries an
# outside project would not link.
if(ISOMESH_SANITIZE OR ISOMESH_BUILD_FUZZERS)
  return()
endif()
foreach(mode package examples deb)
  add_test(NAME install.${mode}
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}
      -DWORK=${PROJECT_BINARY_DIR}/install-test-${mode} -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(install.${mode} PROPERTIES LABELS install TIMEOUT 900)
endforeach()

# The man page agrees with --help.
add_test(NAME install.man_page COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page_test.cmake)
set_tests_properties(install.man_page PROPERTIES LABELS install)
