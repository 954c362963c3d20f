# Fuzz targets (libFuzzer, clang only: -DGDL_BUILD_FUZZERS=ON) and, in every
# test build, their replay over the committed seeds and regression inputs.
#
#   fuzz_parse    the parser and the lowering on arbitrary bytes (load_text)
#   fuzz_image    gdl::osg_image_reader() (SGI check, OSG rgb/png/jpeg) + PNG encoder
#   fuzz_convert  parse, export model and glb/gltf/obj writer, end to end
#   fuzz_parallel the parallel reader of large files against the sequential one
#
# Run one with tools/fuzz.sh TARGET SECONDS (see fuzz/README.md).
find_package(nlohmann_json 3 REQUIRED)

add_library(gdl_fuzz_checks STATIC scene_checks.cpp)
target_link_libraries(gdl_fuzz_checks PUBLIC gdl_parser)
target_compile_definitions(gdl_fuzz_checks PRIVATE
  GDL_FUZZ_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

set(_gdl_fuzz_targets fuzz_parse fuzz_image fuzz_convert fuzz_parallel)
set(fuzz_parse_LIBS gdl_parser)
set(fuzz_image_LIBS gdl_imageio)
set(fuzz_convert_LIBS gdl_converters gdl_imageio nlohmann_json::nlohmann_json)
set(fuzz_parallel_LIBS gdl_parser)
set(fuzz_parse_SEEDS parse)
set(fuzz_image_SEEDS image)
set(fuzz_convert_SEEDS parse)  # the GDL seeds serve every text target
set(fuzz_parallel_SEEDS parse)

foreach(_t ${_gdl_fuzz_targets})
  if(GDL_BUILD_FUZZERS)
    add_executable(${_t} ${_t}.cpp)
    target_link_libraries(${_t} PRIVATE gdl_fuzz_checks ${${_t}_LIBS})
    target_link_options(${_t} PRIVATE -fsanitize=fuzzer)
  endif()
  if(GDL_BUILD_TESTS)
    string(REPLACE "fuzz_" "" _area ${_t})
    add_executable(${_t}_replay ${_t}.cpp replay_main.cpp)
    target_link_libraries(${_t}_replay PRIVATE gdl_fuzz_checks ${${_t}_LIBS})
    add_test(NAME ${_t}_replay
             COMMAND ${_t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${${_t}_SEEDS}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_area}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    gdl_test_timeout(${_t}_replay 300 LABELS fuzz hardening)
    set_tests_properties(${_t}_replay PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  endif()
endforeach()

# fuzz_parallel reads the parser's own driver (gdl_parser/src/parse.hpp).
foreach(_t fuzz_parallel fuzz_parallel_replay)
  if(TARGET ${_t})
    target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR}/gdl_parser/src)
  endif()
endforeach()
