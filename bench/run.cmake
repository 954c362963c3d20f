# bench/run's part of the build, kept apart from bench/CMakeLists.txt so that
# other benchmark programs can be added there without touching this file.
#   tinyobj_parse   tinyobjloader's parse, timed beside gdlinfo's (bench/run "parse")
#   bench_run_dry   CTest: `bench/run --quick --dry-run` (tiny inputs, every command
#                   once, no target judged), so the benchmark itself cannot rot
find_package(tinyobjloader CONFIG QUIET)
if(tinyobjloader_FOUND)
  add_executable(tinyobj_parse ${CMAKE_CURRENT_LIST_DIR}/tinyobj_parse.cpp)
  target_link_libraries(tinyobj_parse PRIVATE tinyobjloader::tinyobjloader)
else()
  message(STATUS "tinyobjloader not found (Debian libtinyobjloader-dev): bench/run will skip its parse")
endif()

if(GDL_BUILD_TESTS)
  # bench/run runs under Debian's /usr/bin/python3 (its shebang), where
  # python3-matplotlib is installed, whatever python3 comes first on PATH.
  add_test(NAME bench_run_dry
           COMMAND ${PROJECT_SOURCE_DIR}/bench/run --quick --dry-run
                   --build-dir ${PROJECT_BINARY_DIR} --json ${CMAKE_CURRENT_BINARY_DIR}/dry-run.json
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  gdl_test_timeout(bench_run_dry 1800 LABELS bench)
endif()
