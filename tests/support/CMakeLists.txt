# gdl_test_support: what every suite shares (scratch directories, files,
# running the programs). No test of its own: the suites are its tests.
add_library(gdl_test_support STATIC test_support.cpp)
target_include_directories(gdl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gdl_test_support PUBLIC gdl_catch_main)
