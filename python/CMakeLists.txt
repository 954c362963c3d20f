# aquasim, the Python module over the simulation library gdl_sim
# (docs/python.md), built into build/python/ so that PYTHONPATH=build/python
# finds it, and its pytest suites registered with CTest (label python).
# Skipped, with a note, when pybind11 is not installed (Debian pybind11-dev).
#
# The interpreter: Debian's /usr/bin/python3 unless Python_EXECUTABLE is
# given, because python3-numpy and python3-pytest install into it and a
# python3 earlier on PATH (pyenv, a venv) usually has neither. The module's
# ABI is CPython's minor version (cpython-311), so any 3.11 imports it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
find_package(nlohmann_json 3 REQUIRED)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found (Debian pybind11-dev): the aquasim Python module is not built")
  return()
endif()

# NO_EXTRAS: no link-time optimization (it would only re-optimize the six
# binding files, serially, at every link) and no strip (symbols for a debugger).
pybind11_add_module(aquasim_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/frame_columns.cpp
  src/gait_binding.cpp
  src/simulation_binding.cpp
  src/python_simulation.cpp)
target_link_libraries(aquasim_python PRIVATE gdl_sim gdl_physics nlohmann_json::nlohmann_json)
set_target_properties(aquasim_python PROPERTIES
  OUTPUT_NAME aquasim
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# `cmake --install`: where Debian's python3 looks for the prefix's packages
# (/usr/lib/python3/dist-packages for /usr, PREFIX/lib/python3.X/dist-packages
# otherwise, which /usr/local's is on sys.path); elsewhere, PYTHONPATH.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_python_dir lib/python3/dist-packages)
else()
  set(_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(GDL_PYTHON_INSTALL_DIR ${_python_dir} CACHE STRING
    "where cmake --install puts the aquasim Python module (relative: under the prefix)")
install(TARGETS aquasim_python LIBRARY DESTINATION ${GDL_PYTHON_INSTALL_DIR})
# A shared module takes the static libraries under gdl_sim whole: they must be
# position-independent (gdl_sim and gdl_parser are already).
set_target_properties(gdl_converters gdl_imageio gdl_assembly gdl_physics PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(GDL_BUILD_TESTS)
  # One CTest test a pytest file, so that ctest -j runs them side by side.
  # pytest's exit codes: 0 passed, 1 a test failed, 2 interrupted, 3 internal
  # error, 4 usage error, 5 no test collected; every one but 0 fails the test
  # (5 included: a suite that collects nothing tests nothing). The suites find
  # the module and the aquasim program through the environment.
  set(_aquasim_py_env PYTHONPATH=${CMAKE_BINARY_DIR}/python AQUASIM_CLI=$<TARGET_FILE:aquasim>
      PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
  if(TARGET free_gait_walk)  # the C++ example the Python one is compared with
    list(APPEND _aquasim_py_env FREE_GAIT_WALK=$<TARGET_FILE:free_gait_walk>)
  endif()
  file(GLOB _aquasim_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_test ${_aquasim_py_tests})
    get_filename_component(_name ${_test} NAME_WE)
    string(REGEX REPLACE "^test_" "python_" _name ${_name})
    add_test(NAME ${_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${_name} PROPERTIES
      LABELS python TIMEOUT 300
      ENVIRONMENT "${_aquasim_py_env}")
  endforeach()
endif()
