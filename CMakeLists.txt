cmake_minimum_required(VERSION 3.20)
project(npsgdl2 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GDL_BUILD_VIEWER "Build the OpenSceneGraph viewer" ON)
option(GDL_BUILD_SIM "Build the Aquarobot simulation" ON)
option(GDL_BUILD_TESTS "Build the Catch2 tests" ON)
option(GDL_BUILD_PYTHON "Build the aquasim Python module (needs pybind11)" ON)
option(GDL_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(GDL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GDL_BUILD_BENCH "Build the benchmark programs (bench/)" ON)

add_compile_options(-Wall -Wextra -Wshadow)
if(GDL_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding fails the test (or stops the fuzzer)
  # instead of scrolling past in the log.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GDL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GDL_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback from every library the fuzz targets reach; the targets
  # themselves link -fsanitize=fuzzer (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# `cmake --install`: the programs in BINDIR, their modules in LIBDIR/gdl/,
# the bundled models in DATADIR/gdl/models/, the Python module in
# GDL_PYTHON_INSTALL_DIR, the osgDB plugin in LIBDIR/osgPlugins-VERSION/.
# A program finds the first two relative to itself (gdl/install_paths.hpp).
include(GNUInstallDirs)
set(GDL_INSTALL_MODULE_SUBDIR ${CMAKE_INSTALL_LIBDIR}/gdl)
set(GDL_INSTALL_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/gdl)
foreach(_kind MODULE DATA)
  if(IS_ABSOLUTE "${GDL_INSTALL_${_kind}_SUBDIR}")
    set(GDL_INSTALL_FULL_${_kind}_DIR "${GDL_INSTALL_${_kind}_SUBDIR}")
  else()
    set(GDL_INSTALL_FULL_${_kind}_DIR "${CMAKE_INSTALL_PREFIX}/${GDL_INSTALL_${_kind}_SUBDIR}")
  endif()
endforeach()
install(DIRECTORY models/ DESTINATION ${GDL_INSTALL_DATA_SUBDIR}/models)

# The shared libraries the programs load only when a job needs them
# (gdl/runtime_module.hpp): OpenSceneGraph's image decoding, assimp's writers.
set(GDL_MODULE_DIR ${CMAKE_BINARY_DIR}/modules)
# gdl_add_module(NAME SOURCES...): such a module, lib${NAME}.so in
# GDL_MODULE_DIR, exporting only what it marks visible. It must link what it
# uses itself (--no-undefined checks it, but under a sanitizer, whose runtime
# is the program's and leaves the module's references to it undefined).
function(gdl_add_module name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${GDL_MODULE_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS ${name} LIBRARY DESTINATION ${GDL_INSTALL_MODULE_SUBDIR})
  if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND NOT GDL_SANITIZE AND NOT GDL_BUILD_FUZZERS)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GdlTesting)

add_subdirectory(gdl_parser)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/converters/CMakeLists.txt)
  add_subdirectory(converters)
endif()
if(GDL_BUILD_VIEWER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
endif()
if(GDL_BUILD_SIM)
  # The simulation library, the experiments over it (sweeps, reports), and the
  # aquasim program that wires them and the viewer's window together.
  add_subdirectory(sim)
  add_subdirectory(physics)
  add_subdirectory(experiments)
  add_subdirectory(aquasim)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(GDL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The plug-in examples (a user's own gait) build over the simulation; after
# enable_testing(), so that their tests are registered.
if(GDL_BUILD_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
# The aquasim Python module over the simulation (python/, docs/python.md);
# python/ returns when pybind11 is not installed. After enable_testing() and the
# examples, for its pytest suites (they run the C++ example's walk too).
if(GDL_BUILD_SIM AND GDL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# libFuzzer targets (GDL_BUILD_FUZZERS), and in every test build the replay of
# their seed and regression inputs through the same entry points.
if((GDL_BUILD_FUZZERS OR GDL_BUILD_TESTS) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
# Benchmark programs (after tools/, whose libraries make their inputs) and the
# dry run of bench/run (after enable_testing, for its test).
if(GDL_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
