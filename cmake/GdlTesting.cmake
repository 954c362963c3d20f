# gdl_add_test(NAME name SOURCES a.cpp ... [LIBS lib ...] [LABELS l ...] [TIMEOUT s])
# One Catch2 executable registered with CTest. The working directory is the
# source tree's root, so tests name data as "tests/data/x.gdl", "models/...".
# Catch2 v2 (Debian 12) is header-only: catch_main.cpp provides main().
find_package(Catch2 2 REQUIRED)

if(NOT TARGET gdl_catch_main)
  add_library(gdl_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
  target_link_libraries(gdl_catch_main PUBLIC Catch2::Catch2)
  target_compile_definitions(gdl_catch_main PUBLIC
    GDL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GDL_BINARY_DIR="${PROJECT_BINARY_DIR}")
endif()

function(gdl_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE gdl_catch_main ${T_LIBS})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} --reporter compact
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()
