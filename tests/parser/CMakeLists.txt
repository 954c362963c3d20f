# Conformance tests of the parser against ../shared/NPSGDL2.md, one file per
# section of the reference; golden inputs in tests/data.
gdl_add_test(NAME parser_tests
  SOURCES
    lexical_test.cpp
    matrix_stack_test.cpp
    state_test.cpp
    primitives_test.cpp
    structure_test.cpp
    grouping_test.cpp
    diagnostics_test.cpp
    large_file_test.cpp
    parallel_reading_test.cpp
    number_test.cpp
  LIBS gdl_parser gdl_test_support
  LABELS parser
  TIMEOUT 120)
# number_test.cpp checks the token reader itself (gdl_parser/src/tokens.hpp).
target_include_directories(parser_tests PRIVATE ${PROJECT_SOURCE_DIR}/gdl_parser/src)
target_include_directories(parser_tests SYSTEM PRIVATE ${FAST_FLOAT_INCLUDE_DIR})
