# Tools built with the project (the Python model generators in modelgen/ need
# no build). gdl_terrain_gen writes large terrains for the benchmarks.
find_package(CLI11 REQUIRED)
add_library(gdl_terrain terrain_gen/terrain_writer.cpp)
target_include_directories(gdl_terrain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/terrain_gen)
target_link_libraries(gdl_terrain PUBLIC gdl_parser)
add_executable(gdl_terrain_gen terrain_gen/main.cpp)
target_link_libraries(gdl_terrain_gen PRIVATE gdl_terrain CLI11::CLI11)
install(TARGETS gdl_terrain_gen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
