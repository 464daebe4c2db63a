# The Python module's tests, with pytest (Debian's python3-pytest), label
# `python`; each file is one ctest test. They import the package from the
# build tree and compare with scikit-image (python3-skimage) where it is there.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "isomesh: the Python tests are not registered (needs python3-pytest)")
  return()
endif()
foreach(name marching_cubes library install labels)
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISOMESH_BUILD_DIR=${PROJECT_BINARY_DIR};ISOMESH_DATA_DIR=${ISOMESH_DATA_DIR}")
endforeach()
