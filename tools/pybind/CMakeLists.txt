# The C++ side of the Python step API (Simulator: reset, step, result), without Python.
invd_library(invd_step_api SOURCES step_simulator.cpp DEPS invd_suite)
set_target_properties(invd_step_api PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The Python module `invdrive` (build/python/invdrive/: _invdrive*.so and __init__.py) and
# invd_python, the conversions it shares with the interpreter that `--planner python:...` embeds
# in the invdrive binary. Without pybind11 (pybind11-dev, python3-dev) neither is built and their
# tests are skipped; the sanitizer build (INVD_SIM_ONLY) builds neither.
if(INVD_SIM_ONLY)
  return()
endif()
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module invdrive is not built "
                 "(apt-get install pybind11-dev python3-dev python3-numpy)")
  return()
endif()

add_library(invd_python STATIC convert.cpp py_planner.cpp)
set_target_properties(invd_python PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(invd_python PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(invd_python PUBLIC invd_step_api pybind11::headers Python::Module)

pybind11_add_module(invdrive_python module.cpp bind_scenarios.cpp bind_sim.cpp bind_suite.cpp
                    bind_dataset.cpp)
target_link_libraries(invdrive_python PRIVATE invd_python)
# The package build/python/invdrive: the compiled _invdrive and an __init__.py that records the
# interpreter it was built for and names it when another one cannot import it.
set_target_properties(invdrive_python PROPERTIES OUTPUT_NAME _invdrive
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/invdrive)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/__init__.py.in
               ${CMAKE_BINARY_DIR}/python/invdrive/__init__.py @ONLY)
