# gdl_add_test(NAME name SOURCES a.cpp ... [LIBS lib ...] [LABELS l ...] [TIMEOUT s]
#              [SPLIT spec ...])
# (TIMEOUT: seconds in a Release build, default 300; see "Timeouts" below)
# One Catch2 executable registered with CTest. The working directory is the
# source tree's root, so tests name data as "tests/data/x.gdl", "models/...".
# SPLIT registers the executable once per Catch2 test spec instead, as
# NAME.1, NAME.2, ... (each with the TIMEOUT), so that `ctest -j` runs the
# parts side by side: for a suite whose cases are long under the sanitizers.
# Together the specs must cover every case ("~[a]~[b]" for the rest). Each
# part runs with GDL_TEST_PART=N, and gdl::test::scratch_dir gives it a
# scratch tree of its own (build/test-scratch-partN/).
# Catch2 v2 (Debian 12) is header-only: catch_main.cpp provides main().
find_package(Catch2 2 REQUIRED)

if(NOT TARGET gdl_catch_main)
  add_library(gdl_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
  target_link_libraries(gdl_catch_main PUBLIC Catch2::Catch2)
  target_compile_definitions(gdl_catch_main PUBLIC
    GDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GDL_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()

# Timeouts. No test asserts how fast something runs (bench/run measures that);
# a timeout only stops a test that hangs. Each is at least 20 times what the
# test takes in a Release build under `ctest -j2` on a 2-core virtual machine
# beside two other builds (load 9; the longest then: bench_run_dry 33 s,
# bad_inputs 17 s, sweep_slurm 15 s, viewer_sim_keys_test 13 s,
# converters_validator 12 s), and never under 60 s. Builds that run slower
# multiply them by GDL_TEST_TIMEOUT_FACTOR: 5 under the sanitizers (the
# sanitize and tsan presets) and in a Debug build, else 1.
set(_gdl_timeout_factor 1)
if(GDL_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize" OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(_gdl_timeout_factor 5)
endif()
set(GDL_TEST_TIMEOUT_FACTOR ${_gdl_timeout_factor} CACHE STRING
    "multiplies every test's timeout (default 5 with sanitizers or Debug, else 1)")

# gdl_test_timeout(test seconds [LABELS ...]): a test's timeout (seconds for a
# Release build, times GDL_TEST_TIMEOUT_FACTOR) and its labels, for tests
# registered with add_test directly (scripts, the fuzzers' replays, bench/run).
function(gdl_test_timeout test seconds)
  math(EXPR _timeout "${seconds} * ${GDL_TEST_TIMEOUT_FACTOR}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${_timeout})
  if(ARGN)
    cmake_parse_arguments(T "" "" "LABELS" ${ARGN})
    set_tests_properties(${test} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

function(gdl_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS;SPLIT" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE gdl_catch_main ${T_LIBS})
  if(NOT T_SPLIT)
    add_test(NAME ${T_NAME} COMMAND ${T_NAME} --reporter compact
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    gdl_test_timeout(${T_NAME} ${T_TIMEOUT} LABELS ${T_LABELS})
    return()
  endif()
  set(_part 0)
  foreach(_spec IN LISTS T_SPLIT)
    math(EXPR _part "${_part} + 1")
    add_test(NAME ${T_NAME}.${_part} COMMAND ${T_NAME} --reporter compact "${_spec}"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    gdl_test_timeout(${T_NAME}.${_part} ${T_TIMEOUT} LABELS ${T_LABELS})
    # scratch_dir (tests/support) gives each part its own tree.
    set_tests_properties(${T_NAME}.${_part} PROPERTIES ENVIRONMENT GDL_TEST_PART=${_part})
  endforeach()
endfunction()
