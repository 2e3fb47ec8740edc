# The Python module's tests: each script is one CTest test; exit 77 is a skip.
set(py_tests test_simulator test_constant_velocity test_planner_fault test_cnn_example
  test_suite_after_simulator)
foreach(t ${py_tests})
  if(TARGET invdrive_python)
    add_test(NAME Python.${t} COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
    set_tests_properties(Python.${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;INVD_SOURCE_DIR=${PROJECT_SOURCE_DIR};INVD_BINARY_DIR=${CMAKE_BINARY_DIR}")
  else()
    add_test(NAME Python.${t} COMMAND sh -c
      "echo 'SKIP: pybind11 was not found, the invdrive module is not built'; exit 77")
    set_tests_properties(Python.${t} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
