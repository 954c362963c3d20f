# Benchmark programs (bench/README.md). bench/run's own targets and test are in run.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
