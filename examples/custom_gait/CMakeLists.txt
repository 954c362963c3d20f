# A researcher's own gait over gdl::sim::Gait, outside sim/: a library, a
# program that walks with it, and a test.
add_library(free_gait free_gait.cpp)
target_include_directories(free_gait PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(free_gait PUBLIC gdl_sim)

add_executable(free_gait_walk free_gait_walk.cpp)
target_link_libraries(free_gait_walk PRIVATE free_gait)

if(GDL_BUILD_TESTS)
  gdl_add_test(NAME example_free_gait_test
    SOURCES free_gait_test.cpp
    LIBS free_gait
    LABELS sim examples TIMEOUT 120)
endif()
